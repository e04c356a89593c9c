#include "SliceStack.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace dsc::detail {
namespace {

using V3 = std::array<double, 3>;

V3 minus(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

}  // namespace

std::string sliceStackProblem(const std::vector<SlicePose>& slices) {
  if (slices.size() < 2) return "";
  const SlicePose& s0 = slices.front();
  const V3 normal = cross(s0.row, s0.column);
  for (const SlicePose& s : slices)
    for (int r = 0; r < 3; ++r)
      if (std::abs(s.row[r] - s0.row[r]) > 1e-4 || std::abs(s.column[r] - s0.column[r]) > 1e-4)
        return "the slices of the series have different orientations";
  std::vector<double> gaps;
  for (std::size_t i = 1; i < slices.size(); ++i) {
    const V3 step = minus(slices[i].position, slices[i - 1].position);
    const double along = dot(step, normal);
    const V3 off = {step[0] - normal[0] * along, step[1] - normal[1] * along, step[2] - normal[2] * along};
    const double across = std::sqrt(dot(off, off));
    if (std::abs(along) < 1e-3) return "two slices share one position (several stacks or echoes in one series?)";
    if (across > std::max(1e-3, 0.01 * std::abs(along))) {
      std::ostringstream msg;
      msg << "slice positions are offset across the slice plane by " << across << " mm per slice"
          << " (gantry tilt or sheared stack); resample the series first";
      return msg.str();
    }
    gaps.push_back(along);
  }
  const auto [lo, hi] = std::minmax_element(gaps.begin(), gaps.end());
  if (*lo * *hi < 0.0) return "slice positions are not monotonic along the slice normal";
  const double mean = dot(minus(slices.back().position, slices.front().position), normal) /
                      static_cast<double>(gaps.size());
  const double tolerance = std::max(1e-3, 0.01 * std::abs(mean));
  if (std::abs(*lo - mean) > tolerance || std::abs(*hi - mean) > tolerance) {
    std::ostringstream msg;
    msg << "uneven slice gaps (" << std::abs(*lo) << " to " << std::abs(*hi)
        << " mm; missing slices?); a regular grid is needed";
    return msg.str();
  }
  return "";
}

}  // namespace dsc::detail
