#include "dsc/StagedFile.h"

#include <signal.h>
#include <sys/stat.h>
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
#include "dsc/OutputTransaction.h"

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
    std::string rest = file.substr(prefix.size());
    rest = rest.substr(0, rest.find('.'));  // a suffix that keeps the extension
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

void requireReplaceable(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return;
  // root may write anything: the permission bits still say what the owner meant.
  const bool readOnly = ::geteuid() == 0 ? (st.st_mode & 0222) == 0 : ::access(path.c_str(), W_OK) != 0;
  if (readOnly) throw OutputError(path + ": the existing file is read-only; remove it or choose another name");
}

void moveIntoPlace(const std::string& temporary, const std::string& destination) {
  struct stat st {};
  if (::stat(destination.c_str(), &st) == 0 && S_ISREG(st.st_mode)) {
    // Failures here are not errors: the new file keeps the mode it was created with.
    (void)::chmod(temporary.c_str(), st.st_mode & 07777);
    if (::geteuid() == 0) (void)::chown(temporary.c_str(), st.st_uid, st.st_gid);
  }
  std::error_code ec;
  fs::rename(temporary, destination, ec);
  if (ec) {
    const std::string reason = ec.message();
    fs::remove(temporary, ec);
    throw OutputError(destination + ": cannot move the written file into place (" + reason + ")");
  }
}

StagedFile::StagedFile(std::string path, const std::string& suffix) : path_(std::move(path)) {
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
  requireReplaceable(path_);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) throw OutputError(path_ + ": directory '" + dir.string() + "' does not exist");
  // A leading dot hides the temporary file from casual listings; pid and counter keep
  // concurrent writers (threads, processes) apart.
  removeLeftovers(dir, target.filename().string());
  static std::atomic<unsigned> counter{0};
  write_ = (dir / ("." + target.filename().string() + ".dscseg-tmp-" + std::to_string(::getpid()) + "-" +
                   std::to_string(counter++) + suffix))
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
  committed_ = true;  // from here the transaction or the rename owns the temporary file
  if (OutputTransaction* t = OutputTransaction::current()) {
    t->adopt(write_, path_);
    return;
  }
  moveIntoPlace(write_, path_);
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
