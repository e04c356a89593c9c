#include "dsc/image/SeparableFilter.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "dsc/HugePages.h"
#include "dsc/Parallel.h"

namespace dsc {

namespace {

int kernelRadius(double sigmaVoxels) { return std::max(1, static_cast<int>(std::ceil(3.0 * sigmaVoxels))); }

}  // namespace

std::vector<double> gaussianKernel(double sigmaVoxels) {
  const int radius = kernelRadius(sigmaVoxels);
  std::vector<double> w(static_cast<std::size_t>(2 * radius + 1));
  double sum = 0.0;
  for (int t = -radius; t <= radius; ++t) {
    const double v = std::exp(-0.5 * t * t / (sigmaVoxels * sigmaVoxels));
    w[static_cast<std::size_t>(t + radius)] = v;
    sum += v;
  }
  for (double& v : w) v /= sum;
  return w;
}

std::vector<double> gaussianDerivativeKernel(double sigmaVoxels) {
  const int radius = kernelRadius(sigmaVoxels);
  std::vector<double> w(static_cast<std::size_t>(2 * radius + 1));
  double moment = 0.0;
  for (int t = -radius; t <= radius; ++t) {
    const double v = t * std::exp(-0.5 * t * t / (sigmaVoxels * sigmaVoxels));
    w[static_cast<std::size_t>(t + radius)] = v;
    moment += v * t;
  }
  for (double& v : w) v /= moment;
  return w;
}

// A row of x at a time: the taps are accumulated over whole rows (contiguous,
// vectorisable), in the same order per voxel as a voxel-by-voxel loop would.
void convolveAxis(const std::vector<float>& in, std::vector<float>& out, const std::array<int, 3>& size, int axis,
                  const std::vector<double>& w) {
  const int radius = static_cast<int>(w.size() / 2);
  const std::size_t nx = static_cast<std::size_t>(size[0]);
  const std::size_t plane = nx * static_cast<std::size_t>(size[1]);
  // Slices of z in parallel; each row is written by one of them alone.
  parallelFor(static_cast<std::size_t>(size[2]), 1, [&](std::size_t kBegin, std::size_t kEnd) {
    std::vector<double> acc(nx);
    std::vector<float> padded(axis == 0 ? nx + 2 * static_cast<std::size_t>(radius) : 0);
    for (std::size_t kk = kBegin; kk < kEnd; ++kk) {
      const int k = static_cast<int>(kk);
      for (int j = 0; j < size[1]; ++j) {
        const std::size_t row = static_cast<std::size_t>(k) * plane + static_cast<std::size_t>(j) * nx;
        float* dst = out.data() + row;
        if (axis == 0) {  // along the row: pad it by clamping, then convolve
          const float* src = in.data() + row;
          for (int t = 0; t < radius; ++t) {
            padded[static_cast<std::size_t>(t)] = src[0];
            padded[nx + static_cast<std::size_t>(radius + t)] = src[nx - 1];
          }
          std::copy(src, src + nx, padded.begin() + radius);
          for (std::size_t i = 0; i < nx; ++i) {
            double a = 0.0;
            for (int t = 0; t <= 2 * radius; ++t)
              a += w[static_cast<std::size_t>(t)] * padded[i + static_cast<std::size_t>(t)];
            dst[i] = static_cast<float>(a);
          }
          continue;
        }
        const int pos = axis == 1 ? j : k;
        const int n = size[axis];
        const std::size_t stride = axis == 1 ? nx : plane;
        const std::size_t base = row - static_cast<std::size_t>(pos) * stride;
        std::fill(acc.begin(), acc.end(), 0.0);
        for (int t = -radius; t <= radius; ++t) {
          const int q = std::clamp(pos + t, 0, n - 1);
          const double wt = w[static_cast<std::size_t>(t + radius)];
          const float* src = in.data() + base + static_cast<std::size_t>(q) * stride;
          for (std::size_t i = 0; i < nx; ++i) acc[i] += wt * src[i];
        }
        for (std::size_t i = 0; i < nx; ++i) dst[i] = static_cast<float>(acc[i]);
      }
    }
  });
}

void convolveSeparable(const std::vector<float>& in, std::vector<float>& out, std::vector<float>& tmp,
                       const std::array<int, 3>& size, const std::array<std::vector<double>, 3>& taps) {
  resizeOnHugePages(out, in.size());
  resizeOnHugePages(tmp, in.size());
  const auto used = [&](int axis) {
    return size[static_cast<std::size_t>(axis)] > 1 && !taps[static_cast<std::size_t>(axis)].empty();
  };
  // The passes alternate between out and tmp, starting so that the last lands in out.
  int passes = 0;
  for (int axis = 0; axis < 3; ++axis) passes += used(axis);
  if (passes == 0) {
    out = in;
    return;
  }
  std::vector<float>* bufs[2] = {&out, &tmp};
  int next = passes % 2 == 1 ? 0 : 1;
  const std::vector<float>* src = &in;
  for (int axis = 0; axis < 3; ++axis) {
    if (!used(axis)) continue;
    convolveAxis(*src, *bufs[next], size, axis, taps[static_cast<std::size_t>(axis)]);
    src = bufs[next];
    next = 1 - next;
  }
}

}  // namespace dsc
