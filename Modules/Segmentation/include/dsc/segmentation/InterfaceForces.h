// The forces on interface vertices: the gradient of the data energy by Gaussian
// quadrature on every interface triangle (paper Eq. 7, or Eq. 9 for probabilities) and
// the gradient of the interface area (Eq. 4). Both are divided by the vertex's lumped
// area (a third of its triangles'), so they are velocities: a data term in [-1, 1] and
// alpha times the mean-curvature normal in voxel units, independent of triangle size.
#pragma once

#include <vector>

#include "dsc/mesh/Complex.h"
#include "dsc/segmentation/DataTerm.h"

namespace dsc {

struct InterfaceForces {
  // Per vertex index (the complex's capacity); zero off the interface.
  std::vector<Vec3> external;   // gradient of the data energy per unit area
  std::vector<Vec3> internal;   // gradient of alpha * area per unit area (voxel units)
  std::vector<Vec3> normal;     // area-weighted normal, from lower to higher label
  std::vector<double> area;     // lumped interface area
  double interfaceArea = 0.0;   // total, physical units
};

// voxelLength: the reference length (cube root of the voxel volume) that makes alpha a
// number in voxel units, whatever the spacing. O(interface triangles x quadrature points).
void computeInterfaceForces(const Complex& c, const DataTerm& data, double alpha,
                            double voxelLength, InterfaceForces& out);

}  // namespace dsc
