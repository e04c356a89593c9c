// Starting DSCSegmentation as a process of its own, its terminal output going to a log,
// and reading its one error line back from that log: what a case and the check of the
// segmentation options have in common.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace dsc::batch {

// Starts args[0] with args, stdout and stderr into `log` (created or truncated).
// Throws OutputError if the log cannot be written or no process can be started.
pid_t startLogged(std::vector<std::string> args, const std::string& log);

// The last "DSCSegmentation: error: ..." line of a log, without that prefix ("" if none).
std::string lastErrorOfLog(const std::string& log);

}  // namespace dsc::batch
