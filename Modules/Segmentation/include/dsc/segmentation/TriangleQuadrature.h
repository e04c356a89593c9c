// Gaussian quadrature on triangles (Dunavant's symmetric rules), chosen by area: the
// external force integrates the image over each interface triangle with about one
// sample per voxel area or better.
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

// The points to integrate over a triangle of `area` (in voxel areas): one point up to
// 1 voxel, 3 up to 4, 6 up to 9, 7 up to 20 voxels; larger triangles are split into
// 4^k congruent sub-triangles with the 7-point rule each. Weights sum to 1. Appends to out.
void quadratureForArea(double area, std::vector<QuadraturePoint>& out);

}  // namespace dsc
