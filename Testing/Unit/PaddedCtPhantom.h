// A small CT in Hounsfield units as scanners write it: air (-1000), a water-like body
// (0 at the centre to 40 at the rim: beam-hardening cupping) with a bone insert (1000), noise of 15 HU, and -1500 outside the reconstruction
// circle (the padding). Truth labels: 0 air (and the padding), 1 body, 2 bone.
#pragma once

#include <cmath>

#include "dsc/image/Volume.h"
#include "dsc/phantom/GaussianNoise.h"

namespace dsc::test {

struct PaddedCt {
  FloatVolume hu;
  LabelVolume truth;
  std::vector<std::uint8_t> padded;  // 1 outside the reconstruction circle
};

inline PaddedCt paddedCtPhantom(int n = 64, int slices = 6) {
  PaddedCt ct;
  ct.hu.geometry.size = {n, n, slices};
  ct.hu.geometry.spacing = {1.0, 1.0, 2.0};
  ct.truth.geometry = ct.hu.geometry;
  const std::size_t count = ct.hu.geometry.voxelCount();
  ct.hu.voxels.resize(count);
  ct.truth.voxels.resize(count);
  ct.padded.resize(count);
  GaussianSource noise(3);
  const double c = 0.5 * (n - 1);
  for (int k = 0; k < slices; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const std::size_t v = ct.hu.linearIndex(i, j, k);
        const double r = std::hypot(i - c, j - c);
        const double bone = std::hypot(i - c - 0.12 * n, j - c);
        int label = 0;
        double value = -1000.0;
        if (r < 0.32 * n) {  // beam hardening: the centre 40 HU darker than the rim
          label = 1;
          const double t = r / (0.32 * n);
          value = 40.0 - 40.0 * (1.0 - t * t);
        }
        if (bone < 0.05 * n) {
          label = 2;
          value = 1000.0;
        }
        value += 15.0 * noise.next();
        if (r > 0.48 * n) {
          ct.padded[v] = 1;
          value = -1500.0;
        }
        ct.hu.voxels[v] = static_cast<float>(value);
        ct.truth.voxels[v] = static_cast<std::uint8_t>(label);
      }
  return ct;
}

}  // namespace dsc::test
