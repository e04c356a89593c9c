#include "dsc/segmentation/Relabelling.h"

#include <algorithm>
#include <cmath>

namespace dsc {

void tetSamplePoints(const Complex& c, Tet t, double voxelVolume, std::vector<Vec3>& out) {
  out.clear();
  const auto& tv = c.tetVertices(t);
  const Vec3 p[4] = {c.position(Vertex(tv[0])), c.position(Vertex(tv[1])),
                     c.position(Vertex(tv[2])), c.position(Vertex(tv[3]))};
  // A barycentric lattice of m subdivisions has m(m+1)(m+2)/6 points: pick m so that
  // there is about one point per voxel.
  const double voxels = std::max(c.volume(t) / voxelVolume, 1e-9);
  const int m = std::clamp(static_cast<int>(std::lround(std::cbrt(6.0 * voxels))), 1, 40);
  for (int a = 0; a < m; ++a)
    for (int b = 0; a + b < m; ++b)
      for (int d = 0; a + b + d < m; ++d) {
        const int e = m - 1 - a - b - d;
        out.push_back(((a + 0.25) * p[0] + (b + 0.25) * p[1] + (d + 0.25) * p[2] +
                       (e + 0.25) * p[3]) /
                      static_cast<double>(m));
      }
}

void tetMeanCosts(const Complex& c, const DataTerm& data, std::vector<double>& cost) {
  const int n = data.phases();
  cost.assign(static_cast<std::size_t>(c.tetCapacity()) * n, 0.0);
  const double voxelVolume = data.grid().voxelVolume();
  std::vector<Vec3> pts;
  std::vector<double> k(n);
  for (Index ti = 0; ti < c.tetCapacity(); ++ti) {
    if (!c.isAlive(Tet(ti))) continue;
    tetSamplePoints(c, Tet(ti), voxelVolume, pts);
    double* out = &cost[static_cast<std::size_t>(ti) * n];
    for (const Vec3& x : pts) {
      data.costs(x, k.data());
      for (int l = 0; l < n; ++l) out[l] += k[l];
    }
    for (int l = 0; l < n; ++l) out[l] /= static_cast<double>(pts.size());
  }
}

long relabelTets(Complex& c, const DataTerm& data, const RelabelParameters& p) {
  const int n = data.phases();
  const double voxelVolume = data.grid().voxelVolume();
  const double voxelArea = p.voxelLength * p.voxelLength;
  static thread_local std::vector<Vec3> pts;
  std::vector<double> cost(n), k(n);
  long changed = 0;
  for (Index ti = 0; ti < c.tetCapacity(); ++ti) {
    const Tet t(ti);
    if (!c.isAlive(t)) continue;
    if (p.interfaceOnly) {
      bool near = false;
      for (Index v : c.tetVertices(t)) near |= c.isInterface(Vertex(v));
      if (!near) continue;
    }
    const Label current = c.label(t);
    // Energy of each label, relative: data (voxel units) + alpha * non-matching face area.
    tetSamplePoints(c, t, voxelVolume, pts);
    std::fill(cost.begin(), cost.end(), 0.0);
    for (const Vec3& x : pts) {
      data.costs(x, k.data());
      for (int l = 0; l < n; ++l) cost[l] += k[l];
    }
    const double perSample = c.volume(t) / voxelVolume / static_cast<double>(pts.size());
    for (int l = 0; l < n; ++l) cost[l] *= perSample;
    for (int i = 0; i < 4; ++i) {
      const Tet nb = c.neighbour(t, i);
      if (!nb.isValid()) continue;  // the box costs nothing
      const auto& tv = c.tetVertices(t);
      const auto& f = kFaceVertex[i];
      const double a = triangleArea(c.position(Vertex(tv[f[0]])), c.position(Vertex(tv[f[1]])),
                                    c.position(Vertex(tv[f[2]]))) / voxelArea;
      for (int l = 0; l < n; ++l)
        if (c.label(nb) != l) cost[l] += p.alpha * a;
    }
    int best = current;
    for (int l = 0; l < n; ++l)
      if (cost[l] < cost[best] - 1e-12) best = l;
    if (best != current) {
      c.setLabel(t, best);
      ++changed;
    }
  }
  return changed;
}

}  // namespace dsc
