// DSCBatch: segment every DICOM series of a folder tree (or the volumes and folders a
// list names), one DSCSegmentation process per case, a few at a time within a memory
// budget. Data enters in BatchCases (the inventory), each case runs in CaseProcess, and
// the tables leave through BatchSummary; CaseResult's markers make a rerun resume.
// Exit status: 0 when every case is done or skipped, 1 when one failed or on an error,
// 2 for a usage problem, 128 + signal when stopped.
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "BatchCases.h"
#include "BatchSummary.h"
#include "CaseProcess.h"
#include "CaseResult.h"
#include "SegmentationOptions.h"
#include "SegmentationProcess.h"
#include "CommaList.h"
#include "ErrorReporting.h"
#include "Version.h"
#include "dsc/Error.h"
#include "dsc/Parallel.h"
#include "dsc/SystemMemory.h"
#include "dsc/export/MeshExport.h"
#include "dsc/io/ImageWriter.h"

namespace {

namespace fs = std::filesystem;
using namespace dsc::batch;

constexpr const char* kProgram = "DSCBatch";

// The formats --export-formats takes: every mesh format but .vtu, which each case writes.
std::vector<std::string> exportFormats() {
  std::vector<std::string> out;
  for (const std::string& ext : dsc::supportedMeshExtensions())
    if (ext != ".vtu") out.push_back(ext.substr(1));
  return out;
}

std::string usage() {
  std::string formats;
  for (const std::string& f : exportFormats()) formats += (formats.empty() ? "" : ", ") + f;
  return "Usage: DSCBatch INPUT OUTPUT_DIR [batch options] [segmentation options]\n"
    "\n"
    "Segments every DICOM series found below INPUT (a folder, any depth), or every\n"
    "folder and volume file named in INPUT (a text or CSV file, one path per line), or\n"
    "the one volume file INPUT is (by its extension), with\n"
    "DSCSegmentation, one case at a time or --jobs at once. Each case gets a folder\n"
    "OUTPUT_DIR/<PatientID>/<StudyInstanceUID>/<SeriesInstanceUID>/ (volumes:\n"
    "OUTPUT_DIR/volumes/<name>/) with mesh.vtu, labels.nrrd and labels.ctbl, stats.json,\n"
    "measurements.csv, preview.png, run.txt and case.log; OUTPUT_DIR/summary.csv and\n"
    "summary.json hold one row per case. Localizers, derived images, series of fewer\n"
    "than --min-slices slices, of mixed slice sizes or with an unreadable file are\n"
    "skipped with the reason. A rerun skips the cases done before and retries none of\n"
    "the failed ones unless asked.\n"
    "\n"
    "Batch options:\n"
    "  --jobs N              Cases run at once (1..256) [1]; each gets the cores / N\n"
    "                        threads unless --threads is given\n"
    "  --memory-limit MB     Memory the running cases may take together, by their\n"
    "                        estimates (about 60 bytes per voxel + 200 MB at the\n"
    "                        default edge; finer edges, --thin-layers and --blur\n"
    "                        add theirs) [what the machine has free]\n"
    "  --force               Run every case again, also those done before\n"
    "  --retry-failed        Run the cases that failed before again\n"
    "  --only KEY            Run only the case of this SeriesInstanceUID (or volume\n"
    "                        path as listed); the summary is left as it is\n"
    "  --list-only           Write OUTPUT_DIR/inventory.csv (the cases, what would be\n"
    "                        done, the memory estimate) and stop\n"
    "  --min-slices N        Fewer slices are no volume (2..100000) [3]\n"
    "  --export-formats E,.. Further mesh files per case, by extension:\n"
    "                        " + formats + "\n"
    "  --quiet               No progress line\n"
    "  --help                This text\n"
    "  --version             The version\n"
    "\n"
    "Segmentation options (--phases, --alpha, --edge-length, --init, --fem-quality, ...)\n"
    "are passed to every case as given; see DSCSegmentation --help. The outputs are\n"
    "DSCBatch's: --labelmap, --stats, --measurements, --preview, --export, --info,\n"
    "--probability-output and --returnparameterfile are refused, and so are probability\n"
    "maps (--probability: they belong to one volume; --orientation makes them per case)\n"
    "and --initial-labels (a label map of one volume).\n"
    "\n"
    "Examples:\n"
    "  DSCBatch /data/pacs-export /data/meshes --jobs 2 --phases 3\n"
    "  DSCBatch cases.txt out --list-only\n";
}

volatile sig_atomic_t gStop = 0;

void onSignal(int s) { gStop = s; }

void installSignals() {
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: the wait for a case returns to look at the flag
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGHUP, &sa, nullptr);
}

struct Options {
  std::string input, output;
  int jobs = 1;
  std::uint64_t memoryLimitMB = 0;
  bool force = false, retryFailed = false, listOnly = false, quiet = false;
  std::string only;
  int minSlices = 3;
  std::vector<std::string> exportExtensions;
  std::vector<std::string> segmentation;  // passed on
};

long integerOption(const std::string& flag, const std::string& text, long lo, long hi) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0 || v < lo || v > hi)
    throw dsc::ParameterError(flag + " must be an integer in " + std::to_string(lo) + ".." + std::to_string(hi) +
                              ", not '" + text + "'");
  return v;
}

Options parse(int argc, char** argv) {
  Options o;
  std::vector<std::string> args(argv + 1, argv + argc);
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") {
      std::cout << usage();
      std::exit(0);
    } else if (a == "--version") {
      std::cout << "DSCBatch version " << dsc::cli::kVersion << std::endl;
      std::exit(0);
    }
  std::size_t i = 0;
  for (; i < args.size() && i < 2; ++i) {
    if (args[i].rfind("--", 0) == 0) break;
    (i == 0 ? o.input : o.output) = args[i];
  }
  if (o.output.empty()) throw dsc::ParameterError("give INPUT and OUTPUT_DIR first (see --help)");
  // Slicer's spelling (--max_iterations) names the same option as the human one.
  const auto dashed = [](std::string f) {
    std::replace(f.begin(), f.end(), '_', '-');
    return f;
  };
  static const std::set<std::string> refused = {"--labelmap", "--stats", "--measurements", "--preview", "--export",
                                                "--info", "--returnparameterfile", "--series-uid", "--quiet",
                                                "--progress", "--slicer-progress", "--xml", "--probability-output"};
  // Maps made for one volume are no input for every case (the orientation maps are made
  // per case with --orientation).
  static const std::set<std::string> perVolume = {"--probability",   "--probability-1", "--probability-2",
                                                  "--probability-3", "--probability-4", "--probability-5",
                                                  "--probability-6"};
  for (; i < args.size(); ++i) {
    std::string flag = args[i], value;
    const bool hasInline = flag.rfind("--", 0) == 0 && flag.find('=') != std::string::npos;
    if (hasInline) {
      value = flag.substr(flag.find('=') + 1);
      flag = flag.substr(0, flag.find('='));
    }
    auto next = [&]() -> std::string {
      if (hasInline) return value;
      if (i + 1 >= args.size()) throw dsc::ParameterError(flag + " needs a value");
      return args[++i];
    };
    if (flag == "--jobs") o.jobs = static_cast<int>(integerOption(flag, next(), 1, 256));
    else if (flag == "--memory-limit") o.memoryLimitMB = static_cast<std::uint64_t>(integerOption(flag, next(), 64, 1L << 30));
    else if (flag == "--min-slices") o.minSlices = static_cast<int>(integerOption(flag, next(), 2, 100000));
    else if (flag == "--only") o.only = next();
    else if (flag == "--export-formats") {
      const std::vector<std::string> known = exportFormats();
      for (std::string ext : dsc::cli::splitList(next(), "--export-formats")) {
        if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
        if (std::find(known.begin(), known.end(), ext) == known.end()) throw dsc::ParameterError("--export-formats: unknown format '" + ext + "' (see --help)");
        o.exportExtensions.push_back(ext);
      }
    } else if (flag == "--force") o.force = true;
    else if (flag == "--retry-failed") o.retryFailed = true;
    else if (flag == "--list-only") o.listOnly = true;
    else if (flag == "--quiet") o.quiet = true;
    else if (refused.count(dashed(flag)))
      throw dsc::ParameterError(flag + ": DSCBatch writes each case's outputs itself (see --help)");
    else if (perVolume.count(dashed(flag)))
      throw dsc::ParameterError(flag + ": probability maps belong to one volume, not to every case of a batch");
    else if (dashed(flag) == "--initial-labels")
      throw dsc::ParameterError(flag + ": a label map belongs to one volume, not to every case of a batch");
    else if (flag.rfind("-", 0) != 0) throw dsc::ParameterError("unexpected argument '" + args[i] + "' (INPUT and OUTPUT_DIR come first)");
    else {
      o.segmentation.push_back(args[i]);  // with its value, if one follows
      if (!hasInline && i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0) o.segmentation.push_back(args[++i]);
    }
  }
  return o;
}

std::string segmentationExecutable() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const fs::path exe = (ec ? fs::path(".") : self.parent_path()) / "DSCSegmentation";
  if (!fs::is_regular_file(exe, ec)) throw dsc::InputError(exe.string() + ": DSCSegmentation is not beside DSCBatch");
  return exe.string();
}

// The segmentation options, tried once on a tiny volume before any case: a typo is a
// usage error now, not a failure of every case.
void checkSegmentationOptions(const std::string& exe, const std::vector<std::string>& options) {
  std::string pattern = (fs::temp_directory_path() / "dscbatch-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) throw dsc::OutputError(pattern + ": cannot create a temporary folder");
  const std::string workDir = pattern;
  struct Remove {
    std::string dir;
    ~Remove() {
      std::error_code e;
      fs::remove_all(dir, e);
    }
  } remove{workDir};
  const std::string probe = (fs::path(workDir) / "options-check.nrrd").string();
  dsc::FloatVolume volume;
  volume.geometry.size = {4, 4, 4};
  for (int k = 0; k < 64; ++k) volume.voxels.push_back(static_cast<float>(k % 4));
  dsc::writeVolume(volume, probe);
  const std::string log = (fs::path(workDir) / "options-check.log").string();
  std::vector<std::string> args = {exe, probe, "--info"};
  args.insert(args.end(), options.begin(), options.end());
  const pid_t pid = startLogged(std::move(args), log);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  const std::string last = lastErrorOfLog(log);
  throw dsc::ParameterError("segmentation options: " + (last.empty() ? "refused by DSCSegmentation" : last));
}

// What the segmentation options change in each case's estimate, read by DSCSegmentation's
// own parser.
CaseEstimateOptions estimateOptions(const std::vector<std::string>& options) {
  std::vector<std::string> args = {"DSCSegmentation", "case.nrrd", "case.vtu"};
  args.insert(args.end(), options.begin(), options.end());
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  const dsc::cli::SegmentationOptions s =
      dsc::cli::parseSegmentationOptions(static_cast<int>(argv.size()), argv.data()).options;
  CaseEstimateOptions e;
  e.run.edgeVoxels = s.edgeVoxels;
  e.edgeLengthMm = s.edgeVoxels > 0.0 ? 0.0 : s.edgeLength;
  e.run.thinLayers = s.thinLayers;
  e.run.blurModel = s.blurSigma > 0.0;
  e.spacing = s.spacing;
  return e;
}

bool hasOption(const std::vector<std::string>& options, const std::string& flag) {
  for (const std::string& o : options)
    if (o == flag || o.rfind(flag + "=", 0) == 0) return true;
  return false;
}

std::string minutes(double seconds) {
  std::ostringstream s;
  if (seconds < 90) s << static_cast<int>(seconds + 0.5) << " s";
  else s << static_cast<int>(seconds / 60 + 0.5) << " min";
  return s.str();
}

int run(int argc, char** argv) {
  const Options o = parse(argc, argv);
  CaseCommand command;
  command.segmentation = segmentationExecutable();
  command.options = o.segmentation;
  command.exportExtensions = o.exportExtensions;
  if (!o.listOnly) checkSegmentationOptions(command.segmentation, command.options);
  const CaseEstimateOptions estimate = estimateOptions(o.segmentation);
  dsc::DicomInventoryParameters inventory;
  inventory.minSlices = static_cast<std::size_t>(o.minSlices);
  std::vector<BatchCase> cases = collectCases(o.input, o.output, inventory);  // refuses OUTPUT inside INPUT
  std::error_code ec;
  fs::create_directories(o.output, ec);
  if (ec || !fs::is_directory(o.output)) throw dsc::OutputError(o.output + ": cannot create the output folder");
  if (::access(o.output.c_str(), W_OK) != 0) throw dsc::OutputError(o.output + ": not writable");
  if (!o.only.empty()) {
    cases.erase(std::remove_if(cases.begin(), cases.end(), [&](const BatchCase& c) { return c.key() != o.only; }),
                cases.end());
    if (cases.empty()) throw dsc::InputError(o.only + ": no such case in " + o.input);
  }
  estimateCases(cases, estimate);
  if (o.listOnly) {
    writeInventory(o.output, cases);
    if (!o.quiet) std::cerr << kProgram << ": " << cases.size() << " cases listed in " << o.output << "/inventory.csv\n";
    return 0;
  }

  const std::string work = (fs::path(o.output) / ".dscbatch" / std::to_string(::getpid())).string();
  fs::create_directories(work, ec);
  if (ec) throw dsc::OutputError(work + ": cannot create the batch's working folder");
  struct RemoveWork {
    std::string dir;
    ~RemoveWork() {
      std::error_code e;
      fs::remove_all(dir, e);
      fs::remove(fs::path(dir).parent_path(), e);  // only if empty
    }
  } removeWork{work};

  command.stageDir = work;
  if (!hasOption(command.options, "--threads")) {
    command.options.push_back("--threads");
    command.options.push_back(std::to_string(std::max(1, dsc::usableThreads(0) / o.jobs)));
  }
  const std::uint64_t budgetMB = o.memoryLimitMB > 0 ? o.memoryLimitMB : dsc::availableMemoryBytes() >> 20;

  std::vector<CaseResult> results(cases.size());
  std::vector<std::size_t> queue;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const BatchCase& c = cases[i];
    CaseResult& r = results[i];
    if (!c.segment) {
      r.status = CaseResult::Status::Skipped;
      r.reason = c.reason;
      continue;
    }
    if (const auto earlier = readMarker(c.outputDir); earlier && !o.force) {
      if (earlier->status == CaseResult::Status::Done || !o.retryFailed) {
        r = *earlier;
        continue;
      }
    }
    if (budgetMB > 0 && c.estimateMB > budgetMB) {
      r.status = CaseResult::Status::Skipped;
      r.reason = "needs about " + std::to_string(c.estimateMB) + " MB, more than the memory limit of " +
                 std::to_string(budgetMB) + " MB";
      continue;
    }
    queue.push_back(i);
  }

  installSignals();
  struct Running {
    std::size_t index;
    std::unique_ptr<CaseProcess> process;
  };
  std::map<pid_t, Running> running;
  std::uint64_t usedMB = 0;
  std::size_t next = 0, finished = 0;
  double secondsSum = 0.0;
  bool forwarded = false;
  auto progress = [&] {
    if (o.quiet) return;
    auto count = [&](CaseResult::Status st) {
      return std::count_if(results.begin(), results.end(), [&](const CaseResult& r) { return r.status == st; });
    };
    const std::size_t left = (queue.size() - next) + running.size();
    std::cerr << kProgram << ": " << cases.size() - left << " of " << cases.size() << " cases finished: "
              << count(CaseResult::Status::Done) << " done, " << count(CaseResult::Status::Failed) << " failed, "
              << count(CaseResult::Status::Skipped) << " skipped; " << running.size() << " running";
    if (finished > 0 && left > 0)
      std::cerr << "; about " << minutes(secondsSum / finished * static_cast<double>(left) / o.jobs) << " left";
    std::cerr << "\n";
  };
  for (std::size_t i : queue) {  // until they end
    results[i].status = CaseResult::Status::Interrupted;
    results[i].reason = "not started: the batch was stopped";
  }
  if (!o.quiet) std::cerr << kProgram << ": " << cases.size() << " cases, " << queue.size() << " to run\n";

  while ((next < queue.size() || !running.empty())) {
    while (!gStop && next < queue.size() && static_cast<int>(running.size()) < o.jobs &&
           (running.empty() || budgetMB == 0 || usedMB + cases[queue[next]].estimateMB <= budgetMB)) {
      const std::size_t i = queue[next++];
      clearMarkers(cases[i].outputDir);
      auto process = std::make_unique<CaseProcess>(cases[i], command);
      results[i].reason = "stopped with the batch";  // until it ends
      usedMB += cases[i].estimateMB;
      const pid_t pid = process->pid();
      running[pid] = Running{i, std::move(process)};
    }
    if (running.empty()) break;  // stopped before the next start
    if (gStop && !forwarded) {
      for (const auto& [pid, r] : running) ::kill(pid, SIGTERM);
      forwarded = true;
    }
    int status = 0;
    rusage usage{};
    const pid_t pid = ::wait4(-1, &status, 0, &usage);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw dsc::InternalError(std::string("wait4: ") + std::strerror(errno));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t i = it->second.index;
    CaseResult r = it->second.process->finish(status, usage.ru_maxrss, gStop != 0);
    running.erase(it);
    usedMB -= cases[i].estimateMB;
    if (r.status == CaseResult::Status::Done || r.status == CaseResult::Status::Failed) writeMarker(cases[i].outputDir, r);
    results[i] = r;
    ++finished;
    secondsSum += r.seconds;
    if (o.only.empty()) writeSummary(o.output, cases, results);
    progress();
  }
  if (o.only.empty()) writeSummary(o.output, cases, results);
  if (gStop) {
    dsc::cli::reportError(kProgram, std::string("stopped by signal ") + std::to_string(gStop) +
                                        "; unfinished cases are not marked and run again next time");
    return 128 + gStop;
  }
  const long failed = std::count_if(results.begin(), results.end(),
                                    [](const CaseResult& r) { return r.status == CaseResult::Status::Failed; });
  if (failed > 0) {
    dsc::cli::reportError(kProgram, std::to_string(failed) + " of " + std::to_string(cases.size()) +
                                        " cases failed (see " + o.output + "/summary.csv)");
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return dsc::cli::runGuarded(kProgram, [&] { return run(argc, argv); });
}
