// One-axis convolutions of a volume's voxel array, the building block of the Gaussian
// smoothing and of Gaussian derivatives (the structure tensor's gradient).
#pragma once

#include <algorithm>
#include <array>
#include <vector>

namespace dsc {

// The widest Gaussian the image filters take, in voxel lengths (of the smallest spacing):
// a kernel of 385 taps. Wider is no longer a local filter, and the cost grows with the
// width: a scale of thousands of voxels would run for hours on a large volume.
inline constexpr double kMaxGaussianScaleVoxels = 64.0;

// That widest scale in mm on a grid of this spacing (of its smallest spacing).
inline double widestGaussianScaleMm(const std::array<double, 3>& spacing) {
  return kMaxGaussianScaleVoxels * std::min({spacing[0], spacing[1], spacing[2]});
}

// A normalised Gaussian of standard deviation sigmaVoxels (> 0), taps for the offsets
// -r..r with r = max(1, ceil(3 sigma)).
std::vector<double> gaussianKernel(double sigmaVoxels);

// The derivative of that Gaussian, scaled so that it returns the exact slope of a linear
// ramp (sum of t * w_t = 1): a derivative per voxel length.
std::vector<double> gaussianDerivativeKernel(double sigmaVoxels);

// out[v] = sum_t taps[t] * in[v + (t - r) e_axis] along `axis` (0 = x, the fastest), edge
// voxels replicated beyond the border. `in` and `out` hold size[0]*size[1]*size[2] values
// and must not alias. Slices run in parallel; the result does not depend on the thread
// count.
void convolveAxis(const std::vector<float>& in, std::vector<float>& out, const std::array<int, 3>& size, int axis,
                  const std::vector<double>& taps);

// in convolved along x, y and z in turn with taps[axis] into out; an axis whose taps are
// empty, or of a single voxel, is left alone (no axis left: a copy). `tmp` is scratch;
// out and tmp are resized to in's size and must not alias it.
void convolveSeparable(const std::vector<float>& in, std::vector<float>& out, std::vector<float>& tmp,
                       const std::array<int, 3>& size, const std::array<std::vector<double>, 3>& taps);

}  // namespace dsc
