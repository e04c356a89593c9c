#include "dsc/StagedFile.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <locale>
#include <system_error>

#include "dsc/Error.h"

namespace dsc {
namespace fs = std::filesystem;

namespace {

// Temporary files of this target left by a writer that no longer runs (killed with
// SIGKILL, or the machine went down): ".NAME.dscseg-tmp-PID-N" with no process PID.
// Another user's or a live process's files are left alone.
void removeLeftovers(const fs::path& dir, const std::string& name) {
  const std::string prefix = "." + name + ".dscseg-tmp-";
  std::error_code ec;
  for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
    const std::string file = it->path().filename().string();
    if (file.rfind(prefix, 0) != 0) continue;
    const std::string rest = file.substr(prefix.size());
    const auto dash = rest.find('-');
    if (dash == 0 || dash == std::string::npos || rest.find_first_not_of("0123456789-") != std::string::npos) continue;
    const long pid = std::strtol(rest.substr(0, dash).c_str(), nullptr, 10);
    if (pid <= 0 || (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)) {
      std::error_code removeError;
      fs::remove(it->path(), removeError);
    }
  }
}

}  // namespace

StagedFile::StagedFile(std::string path) : path_(std::move(path)) {
  if (path_.empty()) throw OutputError("(empty output path): no output file given");
  const fs::path target(path_);
  std::error_code ec;
  const fs::file_status status = fs::status(target, ec);
  if (fs::is_directory(status)) throw OutputError(path_ + ": is a directory, not a file name");
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    direct_ = true;
    write_ = path_;
    return;
  }
  if (!target.has_filename()) throw OutputError(path_ + ": no file name");
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) throw OutputError(path_ + ": directory '" + dir.string() + "' does not exist");
  // A leading dot hides the temporary file from casual listings; pid and counter keep
  // concurrent writers (threads, processes) apart.
  removeLeftovers(dir, target.filename().string());
  static std::atomic<unsigned> counter{0};
  write_ = (dir / ("." + target.filename().string() + ".dscseg-tmp-" + std::to_string(::getpid()) + "-" +
                   std::to_string(counter++)))
               .string();
}

StagedFile::StagedFile(StagedFile&& other) noexcept
    : path_(std::move(other.path_)),
      write_(std::move(other.write_)),
      direct_(other.direct_),
      committed_(other.committed_) {
  other.committed_ = true;  // the moved-from object owns no temporary file any more
}

StagedFile::~StagedFile() {
  if (!committed_ && !direct_ && !write_.empty()) {
    std::error_code ec;
    fs::remove(write_, ec);
  }
}

void StagedFile::write(const std::function<void(std::ostream&)>& produce) {
  errno = 0;
  std::ofstream out(write_, std::ios::binary | std::ios::trunc);
  if (!out) {
    const std::string reason = errno ? std::strerror(errno) : "cannot open";
    throw OutputError(path_ + ": cannot create the file (" + reason + ")");
  }
  // Numbers must not depend on the user's locale (decimal commas, digit grouping).
  out.imbue(std::locale::classic());
  // The stream keeps no error code: errno is read as soon as the stream fails, before
  // anything else can change it (a full disk fails in the middle of produce, when the
  // buffer is written out, and the stream ignores everything after).
  errno = 0;
  produce(out);
  int e = out ? 0 : errno;
  if (!e) {
    errno = 0;
    out.flush();
    if (!out) e = errno;
  }
  out.close();
  if (!e && out.fail()) e = errno;
  if (out.fail() || e) {
    if (!e) e = EIO;
    throw OutputError(path_ + ": write failed (" + std::strerror(e) + (e == ENOSPC ? ": the disk is full" : "") + ")");
  }
}

void StagedFile::commit() {
  if (direct_ || committed_) {
    committed_ = true;
    return;
  }
  std::error_code ec;
  fs::rename(write_, path_, ec);
  if (ec) throw OutputError(path_ + ": cannot move the written file into place (" + ec.message() + ")");
  committed_ = true;
}

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& produce) {
  StagedFile file(path);
  file.write(produce);
  file.commit();
}

void writeFilesAtomically(const std::vector<std::pair<std::string, std::function<void(std::ostream&)>>>& files) {
  std::vector<StagedFile> staged;
  staged.reserve(files.size());
  for (const auto& [path, produce] : files) {
    staged.emplace_back(path);
    staged.back().write(produce);
  }
  for (StagedFile& f : staged) f.commit();
}

}  // namespace dsc
