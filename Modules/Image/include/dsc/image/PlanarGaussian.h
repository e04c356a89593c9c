// A Gaussian flattened onto a plane: wide within the plane, narrow across it. Sheets of
// one kind (the plies of a laminate, the tows of a woven fabric) are stacked across
// their plane, so an average over such a kernel stays within a sheet far longer than an
// isotropic one of the same reach.
#pragma once

#include <array>
#include <vector>

namespace dsc {

// The kernel's covariance, in mm^2 on the image's axes: across^2 n n^T + along^2 (I - n n^T)
// for the unit normal n.
struct PlanarKernel {
  std::array<double, 3> normal{0.0, 0.0, 1.0};  // on the image's axes (mm); any length > 0
  double alongMm = 0.0;   // standard deviation within the plane, >= acrossMm
  double acrossMm = 0.0;  // standard deviation along the normal, > 0
};

// in convolved with the kernel into out, on a grid of `size` voxels of `spacing` mm, edge
// voxels replicated beyond the border. The across part is a separable Gaussian on the
// three axes; the rest of the in-plane part, of variance along^2 - across^2, is three
// one-dimensional Gaussians along lattice directions of the plane (whole steps along the
// two axes least aligned with the normal, the third coordinate followed by linear
// interpolation), chosen by Selling's decomposition so that their variances add up to
// the plane's covariance for any normal and spacing. The interpolation adds up to a
// quarter voxel^2 of variance along the followed axis per line (so across a plane of
// across >= 1 voxel, at most about 0.4 voxel in standard deviation). Deterministic for
// any thread count. out and tmp are resized to in's size and must not alias it. Throws
// ParameterError for a zero or non-finite normal, a grid that in does not fill or of a
// spacing not > 0, or scales that are not finite with 0 < across <= along <=
// kMaxGaussianScaleVoxels (SeparableFilter.h) voxel lengths of the smallest spacing.
void convolvePlanarGaussian(const std::vector<float>& in, std::vector<float>& out, std::vector<float>& tmp,
                            const std::array<int, 3>& size, const std::array<double, 3>& spacing,
                            const PlanarKernel& kernel);

}  // namespace dsc
