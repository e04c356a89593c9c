#include "dsc/export/LabelRasterizer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ExportPhases.h"
#include "dsc/Error.h"

namespace dsc {
namespace {

using Mat3 = std::array<double, 9>;  // row-major
using Vec3 = std::array<double, 3>;

double det(const Mat3& m) {
  return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
}

// Inverse by the adjugate; the caller has checked det != 0.
Mat3 inverse(const Mat3& m) {
  const double d = det(m);
  return {(m[4] * m[8] - m[5] * m[7]) / d, (m[2] * m[7] - m[1] * m[8]) / d, (m[1] * m[5] - m[2] * m[4]) / d,
          (m[5] * m[6] - m[3] * m[8]) / d, (m[0] * m[8] - m[2] * m[6]) / d, (m[2] * m[3] - m[0] * m[5]) / d,
          (m[3] * m[7] - m[4] * m[6]) / d, (m[1] * m[6] - m[0] * m[7]) / d, (m[0] * m[4] - m[1] * m[3]) / d};
}

Vec3 apply(const Mat3& m, const Vec3& v) {
  return {m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
          m[6] * v[0] + m[7] * v[1] + m[8] * v[2]};
}

// Barycentric tolerance: a voxel centre on a shared face must be found by both
// tetrahedra despite rounding, so that the smallest-label rule decides, not rounding.
constexpr double kBarycentricTolerance = 1e-10;
// Slack (in voxels) on each tetrahedron's index bounding box, for the same reason.
constexpr double kBoxSlack = 1e-7;

}  // namespace

LabelRasterization rasterizeLabelsCounted(const TetMesh& mesh, const ImageGeometry& geometry) {
  detail::requireExportableMesh(mesh, "rasterizeLabels");
  for (std::size_t t = 0; t < mesh.labels.size(); ++t) {
    if (mesh.labels[t] > 255) {
      throw ParameterError("rasterizeLabels: tetrahedron " + std::to_string(t) + " has label " +
                           std::to_string(mesh.labels[t]) + ", more than a label map holds (255)");
    }
  }
  for (int a = 0; a < 3; ++a) {
    if (geometry.size[a] <= 0) throw ParameterError("rasterizeLabels: the image geometry is empty");
    if (!(geometry.spacing[a] > 0.0) || !std::isfinite(geometry.spacing[a])) {
      throw ParameterError("rasterizeLabels: the image spacing must be positive");
    }
  }
  // physical = origin + direction * diag(spacing) * index, so index = A^-1 (physical - origin).
  Mat3 a{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) a[3 * r + c] = geometry.direction[3 * r + c] * geometry.spacing[c];
  }
  const double scale = geometry.spacing[0] * geometry.spacing[1] * geometry.spacing[2];
  if (!(std::abs(det(a)) > 1e-12 * scale)) throw ParameterError("rasterizeLabels: the image direction is singular");
  const Mat3 toIndex = inverse(a);

  // Every point in continuous index space once: O(#points).
  std::vector<Vec3> idx(mesh.points.size());
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    const auto& p = mesh.points[i];
    idx[i] = apply(toIndex, {p[0] - geometry.origin[0], p[1] - geometry.origin[1], p[2] - geometry.origin[2]});
  }

  const int unset = std::numeric_limits<int>::max();
  std::vector<int> best(geometry.voxelCount(), unset);
  const auto& size = geometry.size;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    const auto& v = mesh.tets[t];
    const Vec3& c0 = idx[static_cast<std::size_t>(v[0])];
    std::array<int, 3> lo{}, hi{};
    bool empty = false;
    for (int ax = 0; ax < 3; ++ax) {
      double mn = c0[ax], mx = c0[ax];
      for (int k = 1; k < 4; ++k) {
        mn = std::min(mn, idx[static_cast<std::size_t>(v[k])][ax]);
        mx = std::max(mx, idx[static_cast<std::size_t>(v[k])][ax]);
      }
      lo[ax] = std::max(0, static_cast<int>(std::ceil(std::max(mn - kBoxSlack, -1.0))));
      hi[ax] = std::min(size[ax] - 1, static_cast<int>(std::floor(std::min(mx + kBoxSlack, double(size[ax])))));
      empty = empty || lo[ax] > hi[ax];
    }
    if (empty) continue;
    // Barycentric coordinates (b1, b2, b3) = E^-1 (x - c0), E = [c1-c0 c2-c0 c3-c0];
    // affine maps keep barycentric coordinates, so index space serves as well as physical.
    Mat3 e{};
    for (int k = 0; k < 3; ++k) {
      const Vec3& ck = idx[static_cast<std::size_t>(v[k + 1])];
      for (int r = 0; r < 3; ++r) e[3 * r + k] = ck[r] - c0[r];
    }
    const Mat3 bary = inverse(e);
    const int label = mesh.labels[t];
    for (int k = lo[2]; k <= hi[2]; ++k) {
      for (int j = lo[1]; j <= hi[1]; ++j) {
        for (int i = lo[0]; i <= hi[0]; ++i) {
          const Vec3 b = apply(bary, {i - c0[0], j - c0[1], k - c0[2]});
          const double b0 = 1.0 - b[0] - b[1] - b[2];
          if (std::min(std::min(b0, b[0]), std::min(b[1], b[2])) < -kBarycentricTolerance) continue;
          int& slot = best[static_cast<std::size_t>(i) +
                           static_cast<std::size_t>(size[0]) *
                               (static_cast<std::size_t>(j) + static_cast<std::size_t>(size[1]) * k)];
          slot = std::min(slot, label);
        }
      }
    }
  }

  LabelRasterization result;
  result.labels.geometry = geometry;
  result.labels.voxels.resize(best.size());
  for (std::size_t i = 0; i < best.size(); ++i) {
    if (best[i] == unset) {
      ++result.uncoveredVoxels;
      result.labels.voxels[i] = 0;
    } else {
      result.labels.voxels[i] = static_cast<unsigned char>(best[i]);
    }
  }
  return result;
}

LabelVolume rasterizeLabels(const TetMesh& mesh, const ImageGeometry& geometry) {
  return rasterizeLabelsCounted(mesh, geometry).labels;
}

}  // namespace dsc
