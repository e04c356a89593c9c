#include "SegmentationProcess.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "dsc/Error.h"

namespace dsc::batch {

pid_t startLogged(std::vector<std::string> args, const std::string& log) {
  const int logFd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (logFd < 0) throw OutputError(log + ": cannot be written (" + std::strerror(errno) + ")");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int error = errno;
    ::close(logFd);
    throw OutputError(args[0] + ": cannot be started (" + std::strerror(error) + ")");
  }
  if (pid == 0) {
    ::dup2(logFd, 1);
    ::dup2(logFd, 2);
    ::execv(argv[0], argv.data());
    const std::string msg = std::string("DSCSegmentation: error: cannot run ") + argv[0] + ": " + std::strerror(errno) + "\n";
    (void)!::write(2, msg.data(), msg.size());
    ::_exit(127);
  }
  ::close(logFd);
  return pid;
}

std::string lastErrorOfLog(const std::string& log) {
  std::ifstream in(log);
  std::string line, last;
  const std::string prefix = "DSCSegmentation: error: ";
  while (std::getline(in, line))
    if (line.rfind(prefix, 0) == 0) last = line.substr(prefix.size());
  return last;
}

}  // namespace dsc::batch
