// The project's small set of typed errors. Library code throws these and never exits;
// the ITK layer turns them into itk::ExceptionObject, the CLIs into a one-line message.
#pragma once

#include <stdexcept>
#include <string>

namespace dsc {

// Input that cannot be used: unreadable or malformed files, NaN voxels, wrong dimension.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A parameter outside its documented range.
struct ParameterError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// An output that cannot be written (path, permissions, full disk).
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A broken internal invariant: a bug, never the user's fault.
struct InternalError : std::logic_error {
  using std::logic_error::logic_error;
};

}  // namespace dsc
