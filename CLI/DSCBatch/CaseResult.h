// What became of one case, and the marker files that carry it from run to run: a case
// is done only when its marker says so, and the marker is written (under a temporary
// name, then renamed) after all the case's outputs are complete.
#pragma once

#include <optional>
#include <string>

namespace dsc::batch {

struct CaseResult {
  enum class Status { Done, Skipped, Failed, Interrupted };
  Status status = Status::Skipped;
  std::string reason;
  int phases = 0;
  std::string volumesMM3;  // per phase, ';'-separated
  long tetrahedra = 0;
  double seconds = 0.0;
  long peakMB = 0;
  bool earlierRun = false;  // read from the marker of an earlier run
};

const char* statusName(CaseResult::Status s);

// The marker names inside a case's output folder.
inline constexpr const char* kDoneMarker = ".dscbatch-done";
inline constexpr const char* kFailedMarker = ".dscbatch-failed";

// Writes the marker for a Done or Failed result (removing the other one). Throws
// OutputError if it cannot be written.
void writeMarker(const std::string& caseDir, const CaseResult& r);
// The result an earlier run left: Done, Failed, or nothing.
std::optional<CaseResult> readMarker(const std::string& caseDir);
// Removes both markers (a case about to run again).
void clearMarkers(const std::string& caseDir);

}  // namespace dsc::batch
