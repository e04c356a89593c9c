// One case run as a DSCSegmentation process of its own: a crash, a refusal or an
// exhausted memory ends that case only, and its memory goes back when it ends. The
// outputs it writes (mesh, label map and colour table, statistics, measurements,
// preview, exports) appear together or not at all, as every DSCSegmentation run's do;
// its terminal output goes to the case's log.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

#include "BatchCases.h"
#include "CaseResult.h"

namespace dsc::batch {

struct CaseCommand {
  std::string segmentation;            // the DSCSegmentation executable
  std::vector<std::string> options;    // segmentation options passed on as given
  std::vector<std::string> exportExtensions;  // further mesh formats: mesh.<ext>
  std::string stageDir;                // where a DICOM case's slices are linked together
};

class CaseProcess {
 public:
  // Creates the case's folder (and, for DICOM, a folder of links to its slices) and
  // starts the process. Throws OutputError if the folders cannot be made.
  CaseProcess(const BatchCase& c, const CaseCommand& command);
  pid_t pid() const { return pid_; }
  // The result once the process has ended with `status` (from wait4) and `maxrssKB`.
  CaseResult finish(int status, long maxrssKB, bool interrupted) const;

 private:
  const BatchCase& case_;
  std::string stage_;
  std::string stats_, run_;            // the --stats and --returnparameterfile files
  std::vector<std::string> expected_;  // outputs that must exist after success
  pid_t pid_ = -1;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace dsc::batch
