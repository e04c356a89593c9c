// Keeps what third-party readers print to stderr (niftilib's "** ERROR", MetaIO's and
// GDCM's complaints) off the user's terminal: our own checks report each problem as one
// line. The captured text is kept, so an error can quote the library's reason.
#pragma once

#include <string>

namespace dsc::detail {

class StderrCapture {
 public:
  StderrCapture();   // from now on file descriptor 2 goes to a temporary file
  ~StderrCapture();  // restores it
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;

  // The last non-empty line printed so far, without a leading "** ERROR:"-like tag.
  std::string lastLine() const;

  // The capture open on this thread, or nullptr (describe() quotes it).
  static const StderrCapture* active();

 private:
  int saved_ = -1;
  int capture_ = -1;
};

}  // namespace dsc::detail
