#include "dsc/image/PaddingMask.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "dsc/Parallel.h"

namespace dsc {

namespace {

constexpr std::size_t kGrain = std::size_t{1} << 18;

// What one pass over the voxels gathers: how many lie in a class, the lowest of them,
// and the lowest of the others; per chunk on all threads, joined in chunk order (every
// figure exact, whatever the order).
struct ClassCount {
  long count = 0;
  double lowest = std::numeric_limits<double>::infinity();
  double next = std::numeric_limits<double>::infinity();
};

template <class InClass>
ClassCount countClass(const FloatVolume& volume, InClass&& inClass) {
  const std::vector<ClassCount> parts =
      resultsInChunks<ClassCount>(volume.voxels.size(), kGrain, [&](std::size_t begin, std::size_t end) {
        ClassCount q;
        const float* x = volume.voxels.data();
        for (std::size_t i = begin; i < end; ++i) {
          const float v = x[i];
          if (inClass(v)) {
            ++q.count;
            q.lowest = std::min(q.lowest, static_cast<double>(v));
          } else {
            q.next = std::min(q.next, static_cast<double>(v));
          }
        }
        return q;
      });
  ClassCount all;
  for (const ClassCount& q : parts) {
    all.count += q.count;
    all.lowest = std::min(all.lowest, q.lowest);
    all.next = std::min(all.next, q.next);
  }
  return all;
}

template <class InClass>
std::vector<std::uint8_t> classMask(const FloatVolume& volume, InClass&& inClass) {
  std::vector<std::uint8_t> mask(volume.voxels.size());
  parallelFor(mask.size(), kGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) mask[i] = inClass(volume.voxels[i]) ? 1 : 0;
  });
  return mask;
}

PaddingMask declaredPadding(const FloatVolume& volume, double lo, double hi) {
  PaddingMask out;
  const auto inRange = [lo, hi](float v) { return v >= lo && v <= hi; };
  const ClassCount c = countClass(volume, inRange);
  if (c.count == 0 || c.count == static_cast<long>(volume.voxels.size())) return out;  // none, or nothing else
  out.found = out.declared = true;
  out.value = c.lowest;
  out.nextValue = c.next;
  out.voxels = c.count;
  out.padded = classMask(volume, inRange);
  return out;
}

}  // namespace

PaddingMask detectPadding(const FloatVolume& volume, const PaddingParameters& p) {
  PaddingMask out;
  if (volume.voxels.empty()) return out;
  if (p.declared) {
    const double lo = std::min((*p.declared)[0], (*p.declared)[1]);
    const double hi = std::max((*p.declared)[0], (*p.declared)[1]);
    PaddingMask declared = declaredPadding(volume, lo, hi);
    if (declared.found) return declared;
  }
  // The volume's range (finite voxels: readImage refuses others), and then how many
  // voxels hold its minimum and the next value above it.
  const std::size_t n = volume.voxels.size();
  const std::vector<std::pair<float, float>> ranges =
      resultsInChunks<std::pair<float, float>>(n, kGrain, [&](std::size_t begin, std::size_t end) {
        const auto [lo, hi] = std::minmax_element(volume.voxels.begin() + static_cast<std::ptrdiff_t>(begin),
                                                  volume.voxels.begin() + static_cast<std::ptrdiff_t>(end));
        return std::pair<float, float>(*lo, *hi);
      });
  float minimum = ranges[0].first, maximum = ranges[0].second;
  for (const auto& r : ranges) {
    minimum = std::min(minimum, r.first);
    maximum = std::max(maximum, r.second);
  }
  if (!(maximum > minimum) || !(minimum < p.belowValue)) return out;
  const auto atMinimum = [minimum](float v) { return v == minimum; };
  const ClassCount c = countClass(volume, atMinimum);
  const float next = static_cast<float>(c.next);  // a voxel value: exact
  const double share = static_cast<double>(c.count) / static_cast<double>(n);
  if (share < p.minFraction || (next - minimum) < p.minGap * (maximum - minimum)) return out;
  out.found = true;
  out.value = minimum;
  out.nextValue = next;
  out.voxels = c.count;
  out.padded = classMask(volume, atMinimum);
  return out;
}

FloatVolume withPaddingRaised(const FloatVolume& volume, const PaddingMask& mask) {
  FloatVolume out = volume;
  if (!mask.found) return out;
  for (std::size_t i = 0; i < out.voxels.size(); ++i)
    if (mask.padded[i]) out.voxels[i] = static_cast<float>(mask.nextValue);
  return out;
}

}  // namespace dsc
