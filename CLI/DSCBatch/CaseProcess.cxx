#include "CaseProcess.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>

#include "dsc/Error.h"

namespace dsc::batch {
namespace {

namespace fs = std::filesystem;

// The last "DSCSegmentation: error: ..." line of the log, without its prefix.
std::string errorOfLog(const std::string& log) {
  std::ifstream in(log);
  std::string line, last;
  const std::string prefix = "DSCSegmentation: error: ";
  while (std::getline(in, line))
    if (line.rfind(prefix, 0) == 0) last = line.substr(prefix.size());
  return last;
}

std::map<std::string, std::string> returnParameters(const std::string& path) {
  std::map<std::string, std::string> kv;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);)
    if (const auto eq = line.find(" = "); eq != std::string::npos) kv[line.substr(0, eq)] = line.substr(eq + 3);
  return kv;
}

// The final tetrahedron count of a --stats file ("tetrahedra": {..., "final": N}).
long finalTetrahedra(const std::string& stats) {
  std::ifstream in(stats);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto block = text.find("\"tetrahedra\"");
  if (block == std::string::npos) return 0;
  const auto key = text.find("\"final\"", block);
  if (key == std::string::npos) return 0;
  const auto colon = text.find(':', key);
  return colon == std::string::npos ? 0 : std::atol(text.c_str() + colon + 1);
}

}  // namespace

CaseProcess::CaseProcess(const BatchCase& c, const CaseCommand& command) : case_(c) {
  std::error_code ec;
  fs::create_directories(c.outputDir, ec);
  if (ec) throw OutputError(c.outputDir + ": cannot create the case's folder (" + ec.message() + ")");
  const fs::path dir(c.outputDir);
  std::string input = c.volume;
  if (c.dicom) {
    stage_ = (fs::path(command.stageDir) / safeName(c.series.seriesUid, "series")).string();
    fs::remove_all(stage_, ec);
    fs::create_directories(stage_, ec);
    if (ec) throw OutputError(stage_ + ": cannot create the staging folder (" + ec.message() + ")");
    int n = 0;
    for (const std::string& f : c.series.files) {
      fs::create_symlink(fs::absolute(f), fs::path(stage_) / (std::to_string(n++) + ".dcm"), ec);
      if (ec) throw OutputError(stage_ + ": cannot link the series' slices (" + ec.message() + ")");
    }
    input = stage_;
  }
  std::vector<std::string> args = {command.segmentation, input, (dir / "mesh.vtu").string(),
                                   "--labelmap", (dir / "labels.nrrd").string(),
                                   "--stats", (dir / "stats.json").string(),
                                   "--measurements", (dir / "measurements.csv").string(),
                                   "--preview", (dir / "preview.png").string(),
                                   "--returnparameterfile", (dir / "run.txt").string(), "--quiet"};
  expected_ = {args[2], args[4], args[6], args[8], args[10], args[12]};
  if (c.dicom) {
    args.push_back("--series-uid");
    args.push_back(c.series.seriesUid);
  }
  if (!command.exportExtensions.empty()) {
    std::string list;
    for (const std::string& ext : command.exportExtensions) {
      const std::string path = (dir / ("mesh." + ext)).string();
      list += (list.empty() ? "" : ",") + path;
      expected_.push_back(path);
    }
    args.push_back("--export");
    args.push_back(list);
  }
  args.insert(args.end(), command.options.begin(), command.options.end());

  const std::string log = (dir / "case.log").string();
  const int logFd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (logFd < 0) throw OutputError(log + ": cannot be written (" + std::strerror(errno) + ")");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  start_ = std::chrono::steady_clock::now();
  pid_ = ::fork();
  if (pid_ < 0) {
    ::close(logFd);
    throw OutputError(c.outputDir + ": cannot start the case's process (" + std::strerror(errno) + ")");
  }
  if (pid_ == 0) {
    ::dup2(logFd, 1);
    ::dup2(logFd, 2);
    ::execv(argv[0], argv.data());
    const std::string msg = std::string("DSCSegmentation: error: cannot run ") + argv[0] + ": " + std::strerror(errno) + "\n";
    (void)!::write(2, msg.data(), msg.size());
    ::_exit(127);
  }
  ::close(logFd);
}

CaseResult CaseProcess::finish(int status, long maxrssKB, bool interrupted) const {
  CaseResult r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  r.peakMB = maxrssKB / 1024;
  std::error_code ec;
  if (!stage_.empty()) fs::remove_all(stage_, ec);
  const std::string log = (fs::path(case_.outputDir) / "case.log").string();
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    for (const std::string& f : expected_)
      if (!fs::is_regular_file(f, ec)) {
        r.status = CaseResult::Status::Failed;
        r.reason = "the run ended without writing " + fs::path(f).filename().string();
        return r;
      }
    const auto rp = returnParameters(expected_[5]);  // run.txt
    r.status = CaseResult::Status::Done;
    r.volumesMM3 = rp.count("phaseVolumes") ? rp.at("phaseVolumes") : "";
    for (char& ch : r.volumesMM3)
      if (ch == ',') ch = ';';
    r.phases = r.volumesMM3.empty() ? 0 : 1 + static_cast<int>(std::count(r.volumesMM3.begin(), r.volumesMM3.end(), ';'));
    r.tetrahedra = finalTetrahedra(expected_[2]);
    return r;
  }
  if (interrupted) {
    r.status = CaseResult::Status::Interrupted;
    r.reason = "stopped with the batch";
    return r;
  }
  r.status = CaseResult::Status::Failed;
  r.reason = errorOfLog(log);
  // The reader names the staging folder of links: name the series' own folder.
  if (!stage_.empty() && r.reason.rfind(stage_, 0) == 0)
    r.reason = fs::path(case_.series.files.front()).parent_path().string() + r.reason.substr(stage_.size());
  if (r.reason.empty())
    r.reason = WIFSIGNALED(status) ? "the run ended by signal " + std::to_string(WTERMSIG(status))
                                   : "the run ended with exit status " + std::to_string(WEXITSTATUS(status));
  return r;
}

}  // namespace dsc::batch
