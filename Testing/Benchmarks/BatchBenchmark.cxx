// DSCBatchBenchmark: a batch of 20 small DICOM series (phantoms of 64^3, three phases,
// noise variance 0.05) through DSCBatch: one case at a time on one thread, two at a
// time, and two at a time stopped by SIGTERM half-way and resumed. Prints the wall times,
// the sum of the cases' own times, how many cases the resumed run ran, and whether its
// meshes are byte for byte those of the uninterrupted run.
//   build/bin/DSCBatchBenchmark [SERIES] [SIZE]     (20, 64)
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "SyntheticDicom.h"
#include "dsc/phantom/GeneratePhantom.h"

namespace {

namespace fs = std::filesystem;

std::string uidOf(int n) { return "1.2.826.0.1.3680043.2.1125.77." + std::to_string(n); }

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Starts DSCBatch; returns its pid.
pid_t start(const std::string& batch, const std::vector<std::string>& args) {
  std::vector<std::string> all = {batch};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

int finish(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

double caseSeconds(const fs::path& out) {
  std::ifstream in(out / "summary.csv");
  std::string line;
  std::getline(in, line);
  double sum = 0.0;
  while (std::getline(in, line)) {  // seconds is the 13th field; no field before it holds a comma
    std::stringstream r(line);
    std::string f;
    for (int k = 0; k < 13 && std::getline(r, f, ','); ++k) {
    }
    sum += std::atof(f.c_str());
  }
  return sum;
}

int doneMarkers(const fs::path& out, int series) {
  int n = 0;
  for (int k = 1; k <= series; ++k)
    n += fs::exists(out / ("B" + std::to_string(k)) / "1.2.826.0.1.3680043.2.1125.99.1" / uidOf(k) / ".dscbatch-done");
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  const int series = argc > 1 ? std::atoi(argv[1]) : 20;
  const int size = argc > 2 ? std::atoi(argv[2]) : 64;
  const fs::path root = fs::temp_directory_path() / ("dscseg-batch-benchmark-" + std::to_string(::getpid()));
  const std::string batch = (fs::read_symlink("/proc/self/exe").parent_path() / "DSCBatch").string();
  fs::create_directories(root / "in");
  for (int n = 1; n <= series; ++n) {
    dsc::PhantomParameters p;
    p.size = {size, size, size};
    p.noiseVariance = 0.05;
    p.seed = static_cast<std::uint64_t>(n);
    const dsc::PhantomVolumes v = dsc::generatePhantom(p);
    dsc::test::SyntheticSeries s;
    s.seriesUid = uidOf(n);
    s.patientId = "B" + std::to_string(n);
    s.columns = s.rows = size;
    s.pixelSpacing = 1.0;
    s.positions = dsc::test::stackPositions(size, 1.0);
    s.value = [&v](int i, int j, int k) {
      return static_cast<short>(std::lround(1000.0 * v.image.at(i, j, k)) - 500);
    };
    dsc::test::writeSyntheticSeries((root / "in" / std::to_string(n)).string(), "s", s);
  }
  const std::string in = (root / "in").string();
  std::printf("%d DICOM series of %d^3, three phases, noise variance 0.05\n\n", series, size);
  std::printf("| run | exit | wall s | sum of the cases' own s |\n|---|---:|---:|---:|\n");

  const fs::path one = root / "one", two = root / "two", stopped = root / "stopped";
  double t = now();
  int rc = finish(start(batch, {in, one.string(), "--quiet", "--jobs", "1", "--threads", "1", "--phases", "3"}));
  const double wallOne = now() - t;
  std::printf("| --jobs 1 --threads 1 | %d | %.1f | %.1f |\n", rc, wallOne, caseSeconds(one));
  t = now();
  rc = finish(start(batch, {in, two.string(), "--quiet", "--jobs", "2", "--phases", "3"}));
  const double wallTwo = now() - t;
  std::printf("| --jobs 2 | %d | %.1f | %.1f |\n", rc, wallTwo, caseSeconds(two));

  t = now();
  const pid_t pid = start(batch, {in, stopped.string(), "--quiet", "--jobs", "2", "--phases", "3"});
  while (doneMarkers(stopped, series) < series / 2 && now() - t < 3600)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(pid, SIGTERM);
  rc = finish(pid);
  const int before = doneMarkers(stopped, series);
  std::printf("| --jobs 2, SIGTERM once %d of %d were done | %d | %.1f | |\n", series / 2, series, rc, now() - t);
  t = now();
  rc = finish(start(batch, {in, stopped.string(), "--quiet", "--jobs", "2", "--phases", "3"}));
  std::printf("| the same again (resumed: %d cases to run) | %d | %.1f | |\n", series - before, rc, now() - t);

  int same = 0;
  for (int k = 1; k <= series; ++k) {
    const fs::path rel = fs::path("B" + std::to_string(k)) / "1.2.826.0.1.3680043.2.1125.99.1" / uidOf(k) / "mesh.vtu";
    std::ifstream a(two / rel, std::ios::binary), b(stopped / rel, std::ios::binary);
    const std::string x((std::istreambuf_iterator<char>(a)), {}), y((std::istreambuf_iterator<char>(b)), {});
    same += !x.empty() && x == y;
  }
  std::printf("\n--jobs 2 took %.2f x the one-at-a-time wall time; %d of %d cases were done before the stop; "
              "%d of %d meshes of the resumed batch equal the uninterrupted run's\n",
              wallTwo / wallOne, before, series, same, series);
  std::error_code ec;
  fs::remove_all(root, ec);
  return 0;
}
