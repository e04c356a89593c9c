// Atomic output: a file is written under a temporary name in its destination's
// directory and renamed onto the destination only when complete, so that readers never
// see a half-written file and a failure leaves nothing behind.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace dsc {

class StagedFile {
 public:
  // Checks that `path` can be created (its directory exists and is not the path itself)
  // and picks the temporary name. A path naming an existing device, pipe or socket is
  // written directly: renaming over /dev/stdout or /dev/full would replace the node.
  // `suffix` ends the temporary name (writers that choose the format by the extension).
  // Throws OutputError("<path>: <problem>"), also for an existing read-only file.
  explicit StagedFile(std::string path, const std::string& suffix = "");
  ~StagedFile();  // removes the temporary file unless committed
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;
  StagedFile(StagedFile&& other) noexcept;
  StagedFile& operator=(StagedFile&&) = delete;

  const std::string& path() const { return path_; }       // the destination
  const std::string& writePath() const { return write_; }  // where to write now
  bool direct() const { return direct_; }                  // writePath() == path()

  // Writes the file through `produce` (binary mode, classic locale) and checks the
  // stream after closing, which is when a full disk shows. Throws OutputError.
  void write(const std::function<void(std::ostream&)>& produce);
  // Renames the temporary file onto the destination, or hands it to the thread's open
  // OutputTransaction, which renames it with the run's other outputs. Throws OutputError.
  void commit();

 private:
  std::string path_;
  std::string write_;
  bool direct_ = false;
  bool committed_ = false;
};

// Throws OutputError("<path>: ...") when `path` is an existing regular file that its
// owner made read-only (no write permission bit, or none for this user): replacing it
// would silently undo that.
void requireReplaceable(const std::string& path);

// Renames `temporary` onto `destination`, giving it first the permission bits (and, for
// root, the owner) of the file it replaces. Throws OutputError and removes `temporary`.
void moveIntoPlace(const std::string& temporary, const std::string& destination);

// Writes one file atomically.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& produce);

// Writes several files that belong together (TetGen .node/.ele, one STL per phase):
// all are written first, then all renamed, so an error while writing leaves none.
void writeFilesAtomically(const std::vector<std::pair<std::string, std::function<void(std::ostream&)>>>& files);

}  // namespace dsc
