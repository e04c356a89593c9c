// Gaussian quadrature on triangles (Dunavant's symmetric rules), chosen by area: the
// external force integrates the image over each interface triangle with at least
// kQuadraturePointsPerVoxelArea samples per voxel area.
#pragma once

#include <vector>

#include "dsc/mesh/Geometry.h"

namespace dsc {

struct QuadraturePoint {
  double xi[3];  // barycentric coordinates
  double w;      // weight; the weights of a rule sum to 1
};

// Rule exact for polynomials of the given degree (1, 2, 4 or 5; others round up to the
// next available, 5 at most).
const std::vector<QuadraturePoint>& triangleRule(int degree);

// Samples per voxel area. The image varies on the voxel scale (noise, partial-volume
// edges), so a rule sparser than the voxels aliases it: fewer samples than voxels under a
// triangle leave most voxels out of its force, and the vertex positions scatter more.
inline constexpr double kQuadraturePointsPerVoxelArea = 2.0;

// The points to integrate over a triangle of `area` (in voxel areas), at least
// kQuadraturePointsPerVoxelArea per voxel area: one point up to 0.5 voxel, 3 up to 1.5,
// 6 up to 3; larger triangles are split into n^2 congruent sub-triangles (n up to 64)
// with the 7-point rule each. Weights sum to 1. Appends to out.
void quadratureForArea(double area, std::vector<QuadraturePoint>& out);

// The same points, without the copy: a rule kept for the program's life, or for large
// triangles (above 896 voxel areas) `scratch`, filled anew.
const std::vector<QuadraturePoint>& quadratureRuleForArea(double area, std::vector<QuadraturePoint>& scratch);

}  // namespace dsc
