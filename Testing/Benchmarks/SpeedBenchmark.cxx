// DSCSegmentationBenchmark speed: DSCSeg at its defaults against the voxel pipeline a
// user runs instead (curvature-anisotropic diffusion + multi-level Otsu in ITK, then
// CGAL Mesh_3 on that label map where DSCCgalMeshBenchmark is built), on the real cement
// micro-CT, its mirrored 256^3 and 512^3 tilings, and DSCPhantom volumes: wall time, CPU
// time, peak memory, tetrahedra, dihedral range, volume fractions. Also the thread
// scaling (1 and all threads) and the progress cadence.
#include "SpeedBenchmark.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "BenchmarkSupport.h"
#include "dsc/baselines/CurvatureDiffusionOtsuLabels.h"
#include "dsc/baselines/LabelAgreement.h"
#include "dsc/image/IntensityRescale.h"
#include "dsc/io/ImageReader.h"
#include "dsc/io/ImageWriter.h"
#include "dsc/mesh/Measures.h"
#include "dsc/phantom/GeneratePhantom.h"
#include "dsc/segmentation/Segmentation.h"

namespace dsc::bench {

namespace {

using Clock = std::chrono::steady_clock;

double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Resets the kernel's peak-RSS mark (Linux >= 4.0), so that peakRssKb() afterwards is
// the peak of what follows plus what is resident now.
void resetPeakRss() {
  std::ofstream f("/proc/self/clear_refs");
  f << "5";
}

struct Measured {
  double wall = 0, cpu = 0;
  long peakMb = 0;
};

template <class F>
Measured measure(F&& f) {
  resetPeakRss();
  const double c0 = cpuSeconds();
  const auto t0 = Clock::now();
  f();
  Measured m;
  m.wall = std::chrono::duration<double>(Clock::now() - t0).count();
  m.cpu = cpuSeconds() - c0;
  m.peakMb = peakRssKb() / 1024;
  return m;
}

// Each tile of a 2x2x2 (4x4x4, ...) tiling is the volume reflected on the axes where its
// index is odd, so that the texture stays continuous across tile faces.
FloatVolume mirrorTile(const FloatVolume& v, int factor) {
  FloatVolume out;
  out.geometry = v.geometry;
  const auto& n = v.geometry.size;
  for (int a = 0; a < 3; ++a) out.geometry.size[a] = n[a] * factor;
  out.voxels.resize(out.geometry.voxelCount());
  for (int k = 0; k < out.geometry.size[2]; ++k)
    for (int j = 0; j < out.geometry.size[1]; ++j)
      for (int i = 0; i < out.geometry.size[0]; ++i) {
        auto src = [](int x, int m) { return (x / m) % 2 == 0 ? x % m : m - 1 - x % m; };
        out.at(i, j, k) = v.at(src(i, n[0]), src(j, n[1]), src(k, n[2]));
      }
  return out;
}

std::vector<double> fractions(const std::vector<std::uint8_t>& labels, int phases) {
  std::vector<double> f(phases, 0.0);
  for (std::uint8_t l : labels) f[l] += 1.0;
  for (double& x : f) x *= 100.0 / static_cast<double>(labels.size());
  return f;
}

std::string join(const std::vector<double>& v) {
  std::string s;
  char buf[32];
  for (std::size_t k = 0; k < v.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%s%.2f", k ? "/" : "", v[k]);
    s += buf;
  }
  return s;
}

struct Case {
  std::string name;
  FloatVolume image;  // rescaled to [0, 1]
  const LabelVolume* truth = nullptr;
};

double runCase(const Case& k, int threads, bool trace) {
  SegmentationParameters sp;
  sp.phases = 3;
  sp.threads = threads;
  SegmentationResult r;
  double lastReport = 0.0, longestGap = 0.0, lastFraction = -1.0;
  bool monotonic = true;
  const auto t0 = Clock::now();
  auto progress = [&](double fraction, const IterationReport& rep) {
    const double now = std::chrono::duration<double>(Clock::now() - t0).count();
    longestGap = std::max(longestGap, now - lastReport);
    lastReport = now;
    monotonic &= fraction >= lastFraction;
    lastFraction = fraction;
    if (trace)
      std::fprintf(stderr, "  it %3d  %6.2f s  fraction %.3f  E %.1f + %.1f  move %.4f  active %ld  tets %ld\n",
                   rep.iteration, now, fraction, rep.energyExternal, rep.energyInternal, rep.meanDisplacement,
                   rep.activeVertices, rep.tetrahedra);
    return true;
  };
  const Measured m = measure([&] { r = segmentIntensity(k.image, sp, progress); });
  const QualityStats q = qualityStats(r.complex);
  std::string correct = "";
  if (k.truth) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", 100.0 * baselines::correctVoxelFraction(
                                                       LabelVolume{k.image.geometry, r.voxels.labels}, *k.truth));
    correct = buf;
  }
  std::printf("| %s | DSCSeg, %d thread%s | %.2f | %.2f | %ld | %ld | %.1f-%.1f | %s | %s | %d | %.2f / %.2f / %.2f / %.2f / %.2f | %s %.2f s |\n",
              k.name.c_str(), threads, threads == 1 ? "" : "s", m.wall, m.cpu, m.peakMb,
              static_cast<long>(r.complex.tetCount()), q.minDihedral, q.maxDihedral,
              join(fractions(r.voxels.labels, sp.phases)).c_str(), correct.c_str(), r.stats.iterations,
              r.stats.secondsStart, r.stats.secondsForces, r.stats.secondsMesh, r.stats.secondsRelabel,
              r.stats.secondsLabelling,
              monotonic ? "rising, longest gap" : "NOT MONOTONIC, longest gap", longestGap);
  std::fflush(stdout);
  return m.wall;
}

// The program `name` beside this one, or "" where it was not built (DSCCgalMeshBenchmark
// where CGAL was not found at configure time).
std::string siblingProgram(const char* name) {
  char self[4096];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) return {};
  std::string dir(self, static_cast<std::size_t>(n));
  dir.erase(dir.rfind('/') + 1);
  const std::string program = dir + name;
  return ::access(program.c_str(), X_OK) == 0 ? program : std::string();
}

// Waits for the child started at t0: its wall and CPU seconds and its peak memory. False
// if it did not exit with 0.
bool waitForChild(pid_t pid, Clock::time_point t0, Measured& m) {
  int status = 0;
  rusage u{};
  const bool ok = pid > 0 && ::wait4(pid, &status, 0, &u) == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  m.wall = std::chrono::duration<double>(Clock::now() - t0).count();
  m.cpu = u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  m.peakMb = u.ru_maxrss / 1024;
  return ok;
}

// Runs argv in a child process, its output discarded: its wall and CPU seconds and its
// peak memory. False if it did not exit with 0.
bool runChild(const std::vector<std::string>& args, Measured& m) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const auto t0 = Clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {  // only async-signal-safe calls until exec: the parent has threads
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) {
      ::dup2(null, STDOUT_FILENO);
      ::dup2(null, STDERR_FILENO);
    }
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return waitForChild(pid, t0, m);
}

// The number after "key": in a JSON text, searched from `from` on; NaN if absent.
double jsonNumber(const std::string& text, const std::string& key, std::size_t from = 0) {
  const std::size_t at = text.find("\"" + key + "\":", from);
  if (at == std::string::npos) return std::nan("");
  return std::strtod(text.c_str() + at + key.size() + 3, nullptr);
}

// Mesh_3 on `labels` in a child process (its own peak memory): the label map goes through
// a temporary NRRD. False if the child failed.
bool runMesh3(const std::string& program, const LabelVolume& labels, Measured& m, std::string& result) {
  char dir[] = "/tmp/dscseg-speed-XXXXXX";
  if (!::mkdtemp(dir)) return false;
  const std::string file = std::string(dir) + "/labels.nrrd";
  writeVolume(labels, file);
  int out[2];
  if (::pipe(out) != 0) {
    std::remove(file.c_str());
    ::rmdir(dir);
    return false;
  }
  const auto t0 = Clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(out[1], STDOUT_FILENO);
    ::close(out[0]);
    ::close(out[1]);
    ::execl(program.c_str(), program.c_str(), "labels", file.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(out[1]);
  result.clear();
  char buf[512];
  for (ssize_t n; (n = ::read(out[0], buf, sizeof buf)) > 0;) result.append(buf, static_cast<std::size_t>(n));
  ::close(out[0]);
  const bool ok = waitForChild(pid, t0, m);
  std::remove(file.c_str());
  ::rmdir(dir);
  return ok;
}

// DSCSegmentation at its defaults (--phases 3) on the volume, written to a temporary
// NRRD, in a process of its own as a user runs it: a row with the command's wall, CPU
// and peak and the segmentation's own seconds (`total` of its statistics, without the
// reading, the writing and the start-up). Returns those seconds, 0 if it failed.
double runCommandLine(const Case& k, int threads, double& commandWall) {
  static const std::string program = siblingProgram("DSCSegmentation");
  commandWall = 0.0;
  if (program.empty()) return 0.0;
  char dir[] = "/tmp/dscseg-speed-XXXXXX";
  if (!::mkdtemp(dir)) return 0.0;
  const std::string d(dir), in = d + "/in.nrrd", out = d + "/out.vtu", stats = d + "/stats.json",
                    labelmap = d + "/labels.nrrd";
  writeVolume(k.image, in);
  Measured m;
  const bool ok = runChild({program, in, out, "--phases", "3", "--threads", std::to_string(threads), "--quiet",
                            "--stats", stats, "--labelmap", labelmap},
                           m);
  std::string text;
  if (ok) {
    std::ifstream f(stats);
    text.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  }
  const double seconds = jsonNumber(text, "total", text.find("\"seconds\""));
  std::string fractionsText, correct;
  bool labelsRead = false;
  if (ok) {
    const FloatVolume read = readImage(labelmap).volume;
    LabelVolume labels{read.geometry, std::vector<std::uint8_t>(read.voxels.size())};
    labelsRead = read.voxels.size() == k.image.voxels.size();
    for (std::size_t i = 0; i < read.voxels.size(); ++i) {
      labelsRead = labelsRead && read.voxels[i] >= 0.0f && read.voxels[i] < 3.0f;  // phases 0, 1, 2
      labels.voxels[i] = static_cast<std::uint8_t>(read.voxels[i]);
    }
    if (labelsRead) fractionsText = join(fractions(labels.voxels, 3));
    if (labelsRead && k.truth) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.3f", 100.0 * baselines::correctVoxelFraction(labels, *k.truth));
      correct = buf;
    }
  }
  for (const std::string& f : {in, out, stats, labelmap}) std::remove(f.c_str());
  const std::string ctbl = d + "/labels.ctbl";
  std::remove(ctbl.c_str());
  ::rmdir(dir);
  if (!ok || !labelsRead || !(seconds > 0.0)) {
    std::fprintf(stderr, "speed: DSCSegmentation failed on %s\n", k.name.c_str());
    return 0.0;
  }
  commandWall = m.wall;
  const std::size_t tets = text.find("\"tetrahedra\""), dihedral = text.find("\"dihedral_degrees\"");
  std::printf("| %s | DSCSegmentation command, %d thread%s | %.2f | %.2f | %ld | %.0f | %.1f-%.1f | %s | %s | %.0f | segmentation %.2f s | |\n",
              k.name.c_str(), threads, threads == 1 ? "" : "s", m.wall, m.cpu, m.peakMb, jsonNumber(text, "final", tets),
              jsonNumber(text, "min", dihedral), jsonNumber(text, "max", dihedral), fractionsText.c_str(),
              correct.c_str(), jsonNumber(text, "iterations"), seconds);
  std::fflush(stdout);
  return seconds;
}

// The voxel pipeline: diffusion + Otsu, then Mesh_3 on its labels where it is built.
// Returns the pipeline's wall time (0 when Mesh_3 did not run).
double runPipeline(const Case& k) {
  LabelVolume labels;
  const Measured m = measure([&] { labels = baselines::curvatureDiffusionOtsuLabels(k.image, 3); });
  std::string correct = "";
  if (k.truth) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", 100.0 * baselines::correctVoxelFraction(labels, *k.truth));
    correct = buf;
  }
  std::printf("| %s | CurvDiff + Otsu (ITK) | %.2f | %.2f | %ld | | | %s | %s | | | |\n", k.name.c_str(), m.wall,
              m.cpu, m.peakMb, join(fractions(labels.voxels, 3)).c_str(), correct.c_str());
  std::fflush(stdout);
  static const std::string program = siblingProgram("DSCCgalMeshBenchmark");
  if (program.empty()) return 0.0;
  Measured mesh;
  std::string line;
  long tets = 0, points = 0;
  double lo = 0, hi = 0, secs = 0;
  if (!runMesh3(program, labels, mesh, line) ||
      std::sscanf(line.c_str(), "tetrahedra %ld points %ld dihedral %lf-%lf seconds %lf", &tets, &points, &lo, &hi,
                  &secs) != 5) {
    std::fprintf(stderr, "speed: Mesh_3 failed on %s: %s\n", k.name.c_str(), line.c_str());
    return 0.0;
  }
  std::printf("| %s | Mesh_3 (CGAL) on those labels | %.2f | %.2f | %ld | %ld | %.1f-%.1f | | | | | |\n",
              k.name.c_str(), mesh.wall, mesh.cpu, mesh.peakMb, tets, lo, hi);
  std::fflush(stdout);
  return m.wall + mesh.wall;
}

}  // namespace

int speedBenchmark(int argc, char** argv) {
  // speed [cases=cement,cement256,phantom100] [threads=0] [trace|command]
  // "command" adds DSCSegmentation's own runs, each in a process of its own.
  const std::string cases = argc > 2 ? argv[2] : "cement,phantom100,cement256";
  const int threads = argc > 3 ? std::atoi(argv[3]) : 0;
  const bool trace = argc > 4 && std::string(argv[4]) == "trace";
  const bool command = argc > 4 && std::string(argv[4]) == "command";
  const std::string cementPath = "../shared/data/qim3d/cement_128x128x128.tif";
  auto has = [&](const char* name) { return ("," + cases + ",").find("," + std::string(name) + ",") != std::string::npos; };
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::printf("| volume | method | wall s | CPU s | peak MB | tetrahedra | dihedral deg | volume %% per phase | correct %% | iterations | s start / forces / mesh / relabel / labelling | progress |\n");
  std::printf("|---|---|---:|---:|---:|---:|---|---|---:|---:|---|---|\n");
  std::fflush(stdout);

  FloatVolume cement;
  if (has("cement") || has("cement256") || has("cement512")) {
    if (!std::ifstream(cementPath)) {
      std::fprintf(stderr, "speed: %s absent, cement cases skipped\n", cementPath.c_str());
    } else {
      cement = rescaleIntensity(readImage(cementPath).volume, RescaleSettings{});
    }
  }
  std::vector<Case> list;
  PhantomVolumes p100, p512;
  auto phantom = [](int n, double variance) {
    PhantomParameters pp;
    pp.size = {n, n, n};
    pp.noiseVariance = variance;
    pp.seed = 1;
    return generatePhantom(pp);
  };
  if (has("cement") && !cement.voxels.empty()) list.push_back({"cement 128^3", cement});
  if (has("phantom100")) {
    p100 = phantom(100, 0.1);
    list.push_back({"phantom 100^3, variance 0.1", p100.image, &p100.labels});
  }
  if (has("cement256") && !cement.voxels.empty()) list.push_back({"cement mirrored 256^3", mirrorTile(cement, 2)});
  if (has("phantom512")) {
    p512 = phantom(512, 0.05);
    list.push_back({"phantom 512^3, variance 0.05", p512.image, &p512.labels});
  }
  if (has("cement512") && !cement.voxels.empty()) list.push_back({"cement mirrored 512^3", mirrorTile(cement, 4)});
  std::vector<std::string> notes;
  for (const Case& k : list) {
    const double pipeline = runPipeline(k);
    const int n = threads > 0 ? threads : hw;
    const double all = runCase(k, n, trace);
    char buf[256];
    if (pipeline > 0.0) {
      std::snprintf(buf, sizeof buf, "%s: DSCSeg on %d threads takes %.2f x the voxel pipeline's time (%.1f s)",
                    k.name.c_str(), n, all / pipeline, pipeline);
      notes.push_back(buf);
    }
    if (threads == 0 && hw > 1) {
      const double one = runCase(k, 1, false);
      std::snprintf(buf, sizeof buf, "%s: from 1 to %d threads %.2f x", k.name.c_str(), n, one / all);
      notes.push_back(buf);
    }
    if (!command) continue;
    // As a user runs it: each run starts in a fresh process, the state of the runs
    // before it (the heap's pages, the threads' tables) left behind.
    double allWall = 0.0, oneWall = 0.0;
    const double allSeconds = runCommandLine(k, n, allWall);
    if (allSeconds > 0.0 && pipeline > 0.0) {
      std::snprintf(buf, sizeof buf,
                    "%s: through the command line on %d threads the segmentation takes %.2f x the voxel pipeline's "
                    "time, the whole command %.2f x",
                    k.name.c_str(), n, allSeconds / pipeline, allWall / pipeline);
      notes.push_back(buf);
    }
    if (allSeconds > 0.0 && threads == 0 && hw > 1) {
      const double oneSeconds = runCommandLine(k, 1, oneWall);
      if (oneSeconds > 0.0) {
        std::snprintf(buf, sizeof buf, "%s: through the command line from 1 to %d threads %.2f x (the whole command %.2f x)",
                      k.name.c_str(), n, oneSeconds / allSeconds, oneWall / allWall);
        notes.push_back(buf);
      }
    }
  }
  std::printf("\n");
  for (const std::string& line : notes) std::printf("%s\n", line.c_str());
  return 0;
}

}  // namespace dsc::bench
