#include "dsc/io/OutputPath.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "dsc/Error.h"

namespace dsc {

void requireWritableOutput(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) throw OutputError("(empty output path): no output file given");
  std::error_code ec;
  const fs::path p(path);
  if (fs::is_directory(p, ec)) throw OutputError(path + ": is a directory, not a file name");
  if (!p.has_filename()) throw OutputError(path + ": no file name");
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!fs::exists(dir, ec)) throw OutputError(path + ": directory '" + dir.string() + "' does not exist");
  if (!fs::is_directory(dir, ec)) throw OutputError(path + ": '" + dir.string() + "' is not a directory");
  static std::atomic<unsigned> counter{0};
  const fs::path probe =
      dir / (".dscseg-probe-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) {
    throw OutputError(path + ": directory '" + dir.string() + "' is not writable (" + std::strerror(errno) + ")");
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace dsc
