// Whether the slices of a series, in order, form the evenly spaced stack a volume needs:
// one orientation, no two at one position, no offset across the slice plane (gantry
// tilt, a sheared stack), positions monotonic along the normal, even gaps. One rule for
// the reader (slice poses from ITK, in GDCM's order) and the batch inventory (from the
// tags, sorted along the normal).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace dsc::detail {

struct SlicePose {
  std::array<double, 3> position{};  // of the first voxel, mm
  std::array<double, 3> row{}, column{};  // unit direction cosines of the slice's axes
};

// "" if the stack is usable, else what is wrong, e.g. "uneven slice gaps (2 to 5 mm;
// missing slices?); a regular grid is needed".
std::string sliceStackProblem(const std::vector<SlicePose>& slices);

}  // namespace dsc::detail
