#include "dsc/segmentation/RampBands.h"

#include <array>
#include <cmath>

#include "dsc/Error.h"
#include "dsc/Parallel.h"
#include "AxisRuns.h"

namespace dsc {

namespace {

constexpr std::uint8_t kUndecided = 255;
constexpr std::size_t kClasses = 256;

}  // namespace

RampBandStats resolveRampBands(const std::array<int, 3>& size, const std::vector<float>& image,
                               const std::vector<std::uint8_t>& excluded, std::vector<std::uint8_t>& classes,
                               int maxWidth, std::vector<float>* smoothed) {
  const std::size_t nx = static_cast<std::size_t>(size[0]), ny = static_cast<std::size_t>(size[1]);
  const std::size_t n = nx * ny * static_cast<std::size_t>(size[2]);
  if (classes.size() != n || image.size() != n || (!excluded.empty() && excluded.size() != n) ||
      (smoothed && smoothed->size() != n))
    throw InternalError("resolveRampBands: one class, value and exclusion flag per voxel expected");
  if (maxWidth < 1) throw InternalError("resolveRampBands: a band is at least one voxel wide");
  const auto inModel = [&](std::size_t v) { return excluded.empty() || !excluded[v]; };

  // The class means, summed per chunk of fixed size and joined in chunk order.
  constexpr std::size_t kGrain = std::size_t{1} << 16;
  const auto classMeans = [&](const std::vector<float>& values) {
    using Sums = std::array<double, kClasses * 2>;  // the sums, then the counts
    const std::vector<Sums> parts = resultsInChunks<Sums>(n, kGrain, [&](std::size_t begin, std::size_t end) {
      Sums s{};
      for (std::size_t v = begin; v < end; ++v)
        if (inModel(v)) {
          s[classes[v]] += values[v];
          s[kClasses + classes[v]] += 1.0;
        }
      return s;
    });
    std::vector<double> mean(kClasses, 0.0), count(kClasses, 0.0);
    for (const Sums& s : parts)
      for (std::size_t k = 0; k < kClasses; ++k) {
        mean[k] += s[k];
        count[k] += s[kClasses + k];
      }
    for (std::size_t k = 0; k < kClasses; ++k)
      if (count[k] > 0.0) mean[k] /= count[k];
    return mean;
  };
  const std::vector<double> mean = classMeans(image);
  const std::vector<double> smoothedMean = smoothed ? classMeans(*smoothed) : std::vector<double>{};

  // Each band voxel's choice, axis by axis in order: the class nearest its value among its
  // own, the ends of its band and the choice of an earlier axis (the nearest of a union
  // is the nearest of the nearest of each part). Its value is the mean over it and its
  // neighbours across the axis in a band of its class along the axis too: the same place
  // on the ramp, so that the noise of one voxel does not perforate a real layer. Per
  // axis, one pass marks the bands and one decides, one line along the axis per task;
  // the classes are read, not changed, until every axis is done.
  std::vector<std::uint8_t> choice(n, kUndecided), inBand(n, 0);
  const std::size_t stride[3] = {1, nx, nx * ny};
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    const std::size_t len = static_cast<std::size_t>(size[a]);
    const std::uint8_t bit = static_cast<std::uint8_t>(1u << a);
    // Calls visit(first voxel of the run, run length, lo, hi) for each band of a line:
    // runs of one class, all in the model or all out of it.
    const auto eachBand = [&](std::size_t line, const auto& visit) {
      detail::forEachRunOnLine(
          size, a, line, [&](std::size_t v) { return classes[v] | (inModel(v) ? 0x100 : 0); },
          [&](std::size_t k, std::size_t e, const auto& at) {
            if (!inModel(at(k)) || k == 0 || e >= len || e - k > static_cast<std::size_t>(maxWidth)) return;
            const std::uint8_t own = classes[at(k)], lo = classes[at(k - 1)], hi = classes[at(e)];
            if (inModel(at(k - 1)) && inModel(at(e)) && ((lo < own && own < hi) || (hi < own && own < lo)))
              visit(at(k), e - k, lo, hi);
          });
    };
    parallelFor(n / len, 1024, [&](std::size_t begin, std::size_t end) {
      for (std::size_t line = begin; line < end; ++line)
        eachBand(line, [&](std::size_t at, std::size_t run, std::uint8_t, std::uint8_t) {
          for (std::size_t r = 0; r < run; ++r) inBand[at + r * stride[a]] |= bit;
        });
    });
    parallelFor(n / len, 1024, [&](std::size_t begin, std::size_t end) {
      for (std::size_t line = begin; line < end; ++line)
        eachBand(line, [&](std::size_t at, std::size_t run, std::uint8_t lo, std::uint8_t hi) {
          for (std::size_t r = 0; r < run; ++r) {
            const std::size_t v = at + r * stride[a];
            const std::size_t pos[3] = {v % nx, v / nx % ny, v / (nx * ny)};
            double sum = image[v];
            int values = 1;
            for (const int q : {b, c})
              for (const int d : {-1, 1}) {
                if ((d < 0 && pos[q] == 0) || (d > 0 && pos[q] + 1 >= static_cast<std::size_t>(size[q]))) continue;
                const std::size_t w = d < 0 ? v - stride[q] : v + stride[q];
                if ((inBand[w] & bit) && classes[w] == classes[v]) {
                  sum += image[w];
                  ++values;
                }
              }
            const double x = sum / values;
            std::uint8_t best = classes[v];
            for (const std::uint8_t cand : {choice[v], lo, hi})
              if (cand != kUndecided && std::abs(mean[cand] - x) < std::abs(mean[best] - x)) best = cand;
            choice[v] = best;
          }
        });
    });
  }

  // The choices made, with their counts per chunk.
  const std::vector<RampBandStats> parts =
      resultsInChunks<RampBandStats>(n, kGrain, [&](std::size_t begin, std::size_t end) {
        RampBandStats c;
        for (std::size_t v = begin; v < end; ++v) {
          if (choice[v] == kUndecided) continue;
          ++c.bandVoxels;
          if (choice[v] != classes[v]) {
            classes[v] = choice[v];
            if (smoothed) (*smoothed)[v] = static_cast<float>(smoothedMean[choice[v]]);
            ++c.changed;
          }
        }
        return c;
      });
  RampBandStats s;
  for (const RampBandStats& c : parts) {
    s.bandVoxels += c.bandVoxels;
    s.changed += c.changed;
  }
  return s;
}

}  // namespace dsc
