#include "dsc/fem/TetMeshQuality.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dsc/mesh/Geometry.h"

namespace dsc {

std::array<double, 6> tetDihedralDegrees(const TetMesh& mesh, std::size_t t) {
  std::array<Vec3, 4> p;
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& q = mesh.points[static_cast<std::size_t>(mesh.tets[t][k])];
    p[k] = {q[0], q[1], q[2]};
  }
  std::array<double, 6> angles = tetDihedralAngles(p[0], p[1], p[2], p[3]);
  for (double& a : angles) a *= 180.0 / kPi;
  return angles;
}

TetMeshQuality tetMeshQuality(const TetMesh& mesh) {
  TetMeshQuality q;
  q.tetrahedra = static_cast<long>(mesh.tets.size());
  if (mesh.tets.empty()) return q;
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  double minVol = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    std::array<Vec3, 4> p;
    for (std::size_t k = 0; k < 4; ++k) {
      const auto& x = mesh.points[static_cast<std::size_t>(mesh.tets[t][k])];
      p[k] = {x[0], x[1], x[2]};
    }
    const double vol = tetVolume(p[0], p[1], p[2], p[3]);
    minVol = std::min(minVol, vol);
    const int label = t < mesh.labels.size() ? mesh.labels[t] : 0;
    if (label >= 0) {
      if (static_cast<std::size_t>(label) >= q.labelVolumes.size()) q.labelVolumes.resize(static_cast<std::size_t>(label) + 1, 0.0);
      q.labelVolumes[static_cast<std::size_t>(label)] += vol;
    }
    for (const double angle : tetDihedralDegrees(mesh, t)) {
      lo = std::min(lo, angle);
      hi = std::max(hi, angle);
    }
  }
  q.minDihedralDegrees = lo;
  q.maxDihedralDegrees = hi;
  q.minSignedVolume = minVol;
  return q;
}

}  // namespace dsc
