#include "dsc/io/OutputPath.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "dsc/Error.h"
#include "dsc/StagedFile.h"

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
  requireReplaceable(path);
  static std::atomic<unsigned> counter{0};
  // The probe's name is at least as long as the temporary file the writers stage (the
  // name, a leading dot, a ".dscseg-tmp-PID-N" suffix and at most an ".nii.gz"), so a
  // name too long for the file system fails here and not after the computation.
  const fs::path probe = dir / ("." + p.filename().string() + ".dscseg-probe-" + std::to_string(::getpid()) + "-" +
                                std::to_string(counter++) + "-0000000000");
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) {
    if (errno == ENAMETOOLONG)
      throw OutputError(path + ": the file name is too long for this file system (with the temporary suffix "
                               "written beside it)");
    throw OutputError(path + ": directory '" + dir.string() + "' is not writable (" + std::strerror(errno) + ")");
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

namespace {

std::filesystem::path resolved(const std::string& path) {
  std::error_code ec;
  std::filesystem::path p = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec);
  return ec ? std::filesystem::path(path).lexically_normal() : p;
}

bool sameFile(const std::string& a, const std::string& b) {
  if (resolved(a) == resolved(b)) return true;
  std::error_code ec;
  return std::filesystem::exists(a, ec) && std::filesystem::exists(b, ec) && std::filesystem::equivalent(a, b, ec);
}

}  // namespace

void requireDistinctPaths(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    for (const NamedPath& in : inputs)
      if (sameFile(outputs[i].second, in.second))
        throw ParameterError(outputs[i].second + ": " + outputs[i].first + " would replace the input (" + in.first +
                             "); choose another name");
    for (std::size_t j = 0; j < i; ++j)
      if (sameFile(outputs[i].second, outputs[j].second))
        throw ParameterError(outputs[i].second + ": " + outputs[j].first + " and " + outputs[i].first +
                             " name the same file; choose distinct names");
  }
}

}  // namespace dsc
