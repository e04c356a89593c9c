// A 3-D scalar volume with its physical geometry, free of ITK so that the segmentation
// model can use it without ITK headers. Geometry follows ITK: a physical point is
// origin + direction * (index .* spacing), in LPS millimetres.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace dsc {

struct ImageGeometry {
  std::array<int, 3> size{0, 0, 0};               // voxels along i, j, k
  std::array<double, 3> spacing{1.0, 1.0, 1.0};   // mm
  std::array<double, 3> origin{0.0, 0.0, 0.0};    // LPS mm of voxel (0,0,0)'s centre
  std::array<double, 9> direction{1, 0, 0, 0, 1, 0, 0, 0, 1};  // row-major, columns = axes

  std::size_t voxelCount() const {
    return static_cast<std::size_t>(size[0]) * size[1] * size[2];
  }
  bool operator==(const ImageGeometry& o) const {
    return size == o.size && spacing == o.spacing && origin == o.origin && direction == o.direction;
  }
};

// Whether two grids are the same up to the rounding of file formats (NIfTI keeps single
// precision; a reader recomputes the spacing of oblique directions): the same size, and
// spacing and origin within 1e-4 of the smallest voxel length, directions within 1e-4.
inline bool sameGrid(const ImageGeometry& a, const ImageGeometry& b) {
  if (a.size != b.size) return false;
  double voxel = a.spacing[0];
  for (double s : a.spacing) voxel = s < voxel ? s : voxel;
  const double tolerance = 1e-4 * voxel;
  const auto near = [](double x, double y, double t) { return x - y <= t && y - x <= t; };
  for (std::size_t i = 0; i < 3; ++i)
    if (!near(a.spacing[i], b.spacing[i], tolerance) || !near(a.origin[i], b.origin[i], tolerance)) return false;
  for (std::size_t i = 0; i < 9; ++i)
    if (!near(a.direction[i], b.direction[i], 1e-4)) return false;
  return true;
}

// Whether a row-major direction matrix (columns = axes) is a rotation or reflection:
// D^T D = I within `tolerance` in every entry (false for NaN).
inline bool isOrthonormal(const std::array<double, 9>& d, double tolerance) {
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      double dot = 0.0;
      for (int r = 0; r < 3; ++r) dot += d[static_cast<std::size_t>(r * 3 + a)] * d[static_cast<std::size_t>(r * 3 + b)];
      const double off = dot - (a == b ? 1.0 : 0.0);
      if (!(off <= tolerance && -off <= tolerance)) return false;
    }
  return true;
}

// Voxels stored x fastest (index = i + size[0] * (j + size[1] * k)), as ITK stores them.
template <typename T>
struct Volume {
  ImageGeometry geometry;
  std::vector<T> voxels;

  std::size_t linearIndex(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(geometry.size[0]) *
               (static_cast<std::size_t>(j) + static_cast<std::size_t>(geometry.size[1]) * k);
  }
  T& at(int i, int j, int k) { return voxels[linearIndex(i, j, k)]; }
  const T& at(int i, int j, int k) const { return voxels[linearIndex(i, j, k)]; }
};

using FloatVolume = Volume<float>;
using LabelVolume = Volume<unsigned char>;

}  // namespace dsc
