// The structure tensor of a grey image: the local covariance of its gradient. Along a
// fibre the grey value changes least, so the fibre direction is the eigenvector of the
// smallest eigenvalue. No ITK.
#pragma once

#include <array>
#include <functional>
#include <vector>

#include "dsc/image/Volume.h"

namespace dsc {

// The six distinct entries of a symmetric 3x3 tensor: xx, yy, zz, xy, xz, yz.
using SymmetricTensor = std::array<float, 6>;

struct StructureTensorField {
  ImageGeometry geometry;
  // Per voxel (the image's order), in (intensity / mm)^2 on the image's axes (i, j, k),
  // so a direction u on those axes costs u^T S u.
  std::vector<SymmetricTensor> tensors;
};

// S = G_rho * (grad_sigma I)(grad_sigma I)^T: the gradient by Gaussian derivatives of
// standard deviation sigmaMm, the six products smoothed by a Gaussian of rhoMm (both in
// mm, per axis divided by the spacing, so anisotropic voxels are handled). Edge voxels
// are replicated beyond the border. Throws ParameterError unless 0 < sigma and
// 0 < rho (finite), InputError for an empty image. Threads: the voxel passes run in
// parallel and the result does not depend on their number.
// Memory: about 48 bytes per voxel beside the image while it runs, 24 in the result.
// progress, when given, receives the fraction done (rising, 0..1) after each of the nine
// separable convolutions, on the calling thread; it may throw to stop the computation.
StructureTensorField structureTensor(const FloatVolume& image, double sigmaMm, double rhoMm,
                                     const std::function<void(double)>& progress = {});

// Eigenvalues (ascending) and the unit eigenvector of the smallest one, by Eigen's
// closed-form 3x3 solver.
struct TensorEigen {
  std::array<double, 3> values{0.0, 0.0, 0.0};
  std::array<double, 3> smallest{1.0, 0.0, 0.0};
};
TensorEigen tensorEigen(const SymmetricTensor& s);

// u^T S u for a direction u on the image's axes.
inline double directionalEnergy(const SymmetricTensor& s, const std::array<double, 3>& u) {
  return s[0] * u[0] * u[0] + s[1] * u[1] * u[1] + s[2] * u[2] * u[2] +
         2.0 * (s[3] * u[0] * u[1] + s[4] * u[0] * u[2] + s[5] * u[1] * u[2]);
}

}  // namespace dsc
