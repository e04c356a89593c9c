// A check of a NIfTI (or ANALYZE 7.5) header before ITK's niftilib reads it. ITK takes
// the orientation from the qform or sform through a singular value decomposition whose
// LINPACK routine never returns on some values (denormals, infinities): the process
// hangs. Such headers are refused here.
#pragma once

#include <string>

namespace dsc::detail {

// "" for a file not named .nii, .nii.gz or .hdr, or shorter than a header (the reader
// decides), or for a NIfTI-1/ANALYZE (348-byte) or NIfTI-2 (540-byte) header whose voxel
// sizes and, where their codes are set, qform and sform are finite, not denormal, and
// within 1e9 in magnitude (voxel sizes within 1e6); otherwise what is wrong, e.g. "the
// sform (srow_x[3]) holds 5.8e+13, beyond 1e9", or a size field that is neither.
std::string niftiHeaderProblem(const std::string& path);

}  // namespace dsc::detail
