#include "CaseProcess.h"

#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>

#include "SegmentationProcess.h"
#include "dsc/Error.h"

namespace dsc::batch {
namespace {

namespace fs = std::filesystem;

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
  const std::string mesh = (dir / "mesh.vtu").string(), labels = (dir / "labels.nrrd").string(),
                    measurements = (dir / "measurements.csv").string(), preview = (dir / "preview.png").string();
  stats_ = (dir / "stats.json").string();
  run_ = (dir / "run.txt").string();
  std::vector<std::string> args = {command.segmentation, input, mesh, "--labelmap", labels, "--stats", stats_,
                                   "--measurements", measurements, "--preview", preview,
                                   "--returnparameterfile", run_, "--quiet"};
  expected_ = {mesh, labels, stats_, measurements, preview, run_};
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
  start_ = std::chrono::steady_clock::now();
  pid_ = startLogged(std::move(args), (dir / "case.log").string());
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
    const auto rp = returnParameters(run_);
    r.status = CaseResult::Status::Done;
    r.volumesMM3 = rp.count("phaseVolumes") ? rp.at("phaseVolumes") : "";
    for (char& ch : r.volumesMM3)
      if (ch == ',') ch = ';';
    r.phases = r.volumesMM3.empty() ? 0 : 1 + static_cast<int>(std::count(r.volumesMM3.begin(), r.volumesMM3.end(), ';'));
    r.tetrahedra = finalTetrahedra(stats_);
    return r;
  }
  if (interrupted) {
    r.status = CaseResult::Status::Interrupted;
    r.reason = "stopped with the batch";
    return r;
  }
  r.status = CaseResult::Status::Failed;
  r.reason = lastErrorOfLog(log);
  // The reader names the staging folder of links: name the series' own folder.
  if (!stage_.empty() && r.reason.rfind(stage_, 0) == 0)
    r.reason = fs::path(case_.series.files.front()).parent_path().string() + r.reason.substr(stage_.size());
  if (r.reason.empty())
    r.reason = WIFSIGNALED(status) ? "the run ended by signal " + std::to_string(WTERMSIG(status))
                                   : "the run ended with exit status " + std::to_string(WEXITSTATUS(status));
  return r;
}

}  // namespace dsc::batch
