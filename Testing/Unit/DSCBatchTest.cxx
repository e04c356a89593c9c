// DSCBatch on a folder tree as a PACS export gives it: two patients, three studies; one
// series to segment, one whose segmentation fails (no contrast), a localizer, a derived
// series, a series too short, one with a truncated slice, one with uneven gaps, and a
// file that is not DICOM. Checks the summary, the case folders and markers, resuming
// (also after a kill), --retry-failed, --force, --list-only, the Snakemake workflow
// (locally and on SLURM), the refusals (an output inside the input, an unknown
// segmentation option), and the memory estimates the scheduling goes by.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "SyntheticDicom.h"
#include "TestSupport.h"

namespace {

namespace fs = std::filesystem;
using dsc::test::CommandResult;
using dsc::test::runCommand;

const std::string kBatch = dsc::test::binDir() + "/DSCBatch";

std::string quote(const std::string& s) { return "'" + s + "'"; }

const std::string kStudyA = "1.2.826.0.1.3680043.2.1125.99.1";
const std::string kStudyB = "1.2.826.0.1.3680043.2.1125.99.2";

dsc::test::SyntheticSeries series(const std::string& uid, int slices, const std::string& description,
                                  const std::string& patient = "P1", const std::string& study = kStudyA) {
  dsc::test::SyntheticSeries s;
  s.seriesUid = uid;
  s.description = description;
  s.patientId = patient;
  s.studyUid = study;
  s.columns = 16;
  s.rows = 16;
  s.positions = dsc::test::stackPositions(slices, 2.0);
  return s;
}

// The fields of one CSV line (RFC 4180 quoting; no field of these tests spans lines).
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      out.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

// A batch's table (summary.csv, inventory.csv) as rows of (series -> column -> value).
std::map<std::string, std::map<std::string, std::string>> table(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = fields(line);
  std::map<std::string, std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = fields(line);
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; k < header.size() && k < f.size(); ++k) row[header[k]] = f[k];
    rows[row["series"]] = row;
  }
  return rows;
}

std::map<std::string, std::map<std::string, std::string>> summary(const fs::path& out) {
  return table(out / "summary.csv");
}

class DSCBatch : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string tree = input.path().string();
    dsc::test::writeSyntheticSeries(tree + "/p1/ct", "s", series(kGood, 12, "body"));
    auto loc = series("1.2.826.0.1.3680043.2.1125.8.2", 3, "scout");
    loc.imageType = "ORIGINAL\\PRIMARY\\LOCALIZER";
    dsc::test::writeSyntheticSeries(tree + "/p1/loc", "l", loc);
    auto derived = series("1.2.826.0.1.3680043.2.1125.8.3", 12, "mip");
    derived.imageType = "DERIVED\\SECONDARY\\MIP";
    dsc::test::writeSyntheticSeries(tree + "/p1/mip", "d", derived);
    dsc::test::writeSyntheticSeries(tree + "/p2/short", "t", series("1.2.826.0.1.3680043.2.1125.8.4", 2, "two", "P2"));
    dsc::test::writeSyntheticSeries(tree + "/p2/cut", "c", series(kCut, 6, "cut", "P2"));
    const std::string victim = tree + "/p2/cut/c3.dcm";
    const std::string bytes = dsc::test::readBytes(victim);
    dsc::test::writeBytes(victim, bytes.substr(0, bytes.size() - 100));
    auto uneven = series(kUneven, 5, "uneven", "P2", kStudyB);
    uneven.positions = {{0, 0, 0}, {0, 0, 2}, {0, 0, 4}, {0, 0, 9}, {0, 0, 11}};
    dsc::test::writeSyntheticSeries(tree + "/p2/uneven", "u", uneven);
    auto flat = series(kFlat, 6, "flat", "P2", kStudyB);  // every voxel one value
    flat.paddingValue = -700;
    flat.paddedColumns = flat.columns;
    dsc::test::writeSyntheticSeries(tree + "/p2/deep/er/flat", "f", flat);
    dsc::test::writeBytes(tree + "/p2/notes.txt", "not an image\n");
  }
  CommandResult batch(const std::string& options) {
    return runCommand(quote(kBatch) + " " + quote(input.path().string()) + " " + quote(out.string()) +
                      " --quiet --phases 2 " + options);
  }
  // Another run's outputs (in `other`) against DSCBatch's own (in `out`): the same
  // statuses, reasons and tetrahedra, and the same mesh.
  void expectTheSameRun(const fs::path& other) const {
    const auto direct = summary(out);
    auto rows = summary(other);
    ASSERT_EQ(rows.size(), direct.size());
    for (const auto& [uid, row] : direct) {
      EXPECT_EQ(rows[uid]["status"], row.at("status")) << uid;
      EXPECT_EQ(rows[uid]["reason"], row.at("reason")) << uid;
      EXPECT_EQ(rows[uid]["tetrahedra"], row.at("tetrahedra")) << uid;
    }
    const fs::path rel = fs::relative(caseDir(kGood), out);
    EXPECT_EQ(dsc::test::readBytes((other / rel / "mesh.vtu").string()),
              dsc::test::readBytes((out / rel / "mesh.vtu").string()));
  }
  fs::path caseDir(const std::string& uid, const std::string& patient = "P1",
                   const std::string& study = kStudyA) const {
    return out / patient / study / uid;
  }

  const std::string kGood = "1.2.826.0.1.3680043.2.1125.8.1";
  const std::string kCut = "1.2.826.0.1.3680043.2.1125.8.5";
  const std::string kUneven = "1.2.826.0.1.3680043.2.1125.8.6";
  const std::string kFlat = "1.2.826.0.1.3680043.2.1125.8.7";
  dsc::test::TempDir input, output;
  fs::path out = output.path() / "meshes";
};

TEST_F(DSCBatch, SegmentsSkipsAndReportsEverySeries) {
  const CommandResult r = batch("--jobs 2");  // the two cases to run, at once
  EXPECT_EQ(r.exitCode, 1) << r.output;       // one of them failed
  EXPECT_NE(r.output.find("DSCBatch: error: 1 of 7 cases failed"), std::string::npos) << r.output;
  auto rows = summary(out);
  ASSERT_EQ(rows.size(), 7u);
  EXPECT_EQ(rows[kGood]["status"], "done");
  EXPECT_EQ(rows[kGood]["phases"], "2");
  EXPECT_EQ(rows[kGood]["size"], "16x16x12");
  EXPECT_GT(std::stol(rows[kGood]["tetrahedra"]), 0);
  EXPECT_EQ(rows["1.2.826.0.1.3680043.2.1125.8.2"]["status"], "skipped");
  EXPECT_NE(rows["1.2.826.0.1.3680043.2.1125.8.2"]["reason"].find("localizer"), std::string::npos);
  EXPECT_NE(rows["1.2.826.0.1.3680043.2.1125.8.3"]["reason"].find("derived"), std::string::npos);
  EXPECT_NE(rows["1.2.826.0.1.3680043.2.1125.8.4"]["reason"].find("fewer than the 3"), std::string::npos)
      << rows["1.2.826.0.1.3680043.2.1125.8.4"]["reason"];
  EXPECT_NE(rows[kCut]["reason"].find("unreadable file c3.dcm: truncated"), std::string::npos);
  EXPECT_EQ(rows[kUneven]["status"], "skipped");
  EXPECT_NE(rows[kUneven]["reason"].find("uneven slice gaps (2 to 5 mm"), std::string::npos) << rows[kUneven]["reason"];
  EXPECT_EQ(rows[kFlat]["status"], "failed");
  EXPECT_NE(rows[kFlat]["reason"].find("no contrast"), std::string::npos) << rows[kFlat]["reason"];
  EXPECT_EQ(rows[kFlat]["patient"], "P2");
  EXPECT_EQ(rows[kFlat]["study"], kStudyB);

  for (const char* f : {"mesh.vtu", "labels.nrrd", "labels.ctbl", "stats.json", "measurements.csv", "preview.png",
                        "run.txt", "case.log", ".dscbatch-done"})
    EXPECT_TRUE(fs::is_regular_file(caseDir(kGood) / f)) << f;
  const fs::path flatDir = caseDir(kFlat, "P2", kStudyB);
  EXPECT_TRUE(fs::is_regular_file(flatDir / ".dscbatch-failed"));
  EXPECT_FALSE(fs::exists(flatDir / "mesh.vtu"));
  EXPECT_FALSE(fs::exists(caseDir(kUneven, "P2", kStudyB)));  // skipped: no folder
  EXPECT_FALSE(fs::exists(out / ".dscbatch"));
  EXPECT_TRUE(fs::is_regular_file(out / "summary.json"));
  EXPECT_EQ(dsc::test::readBytes((input.path() / "p2/notes.txt").string()), "not an image\n");  // input untouched

  // A rerun resumes: nothing runs again, the failed case stays failed.
  const auto goodLog = fs::last_write_time(caseDir(kGood) / "case.log");
  const auto failedLog = fs::last_write_time(flatDir / "case.log");
  EXPECT_EQ(batch("").exitCode, 1);
  EXPECT_EQ(fs::last_write_time(caseDir(kGood) / "case.log"), goodLog);
  EXPECT_EQ(fs::last_write_time(flatDir / "case.log"), failedLog);
  EXPECT_EQ(summary(out)[kGood]["status"], "done");

  // --retry-failed runs the failed case again; --force every case.
  EXPECT_EQ(batch("--retry-failed").exitCode, 1);
  EXPECT_NE(fs::last_write_time(flatDir / "case.log"), failedLog);
  EXPECT_EQ(fs::last_write_time(caseDir(kGood) / "case.log"), goodLog);
  EXPECT_EQ(batch("--force --only " + kGood).exitCode, 0);
  EXPECT_NE(fs::last_write_time(caseDir(kGood) / "case.log"), goodLog);
}

TEST_F(DSCBatch, ListOnlyWritesTheInventoryAndRunsNothing) {
  const CommandResult r = batch("--list-only");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  const std::string inventory = dsc::test::readBytes((out / "inventory.csv").string());
  EXPECT_EQ(std::count(inventory.begin(), inventory.end(), '\n'), 8);  // header + 7 series
  EXPECT_NE(inventory.find(kGood), std::string::npos);
  EXPECT_NE(inventory.find(",segment,"), std::string::npos);
  EXPECT_NE(inventory.find(",skip,"), std::string::npos);
  EXPECT_FALSE(fs::exists(caseDir(kGood)));
}

TEST_F(DSCBatch, RefusesAnOutputInsideTheInputAndUnknownOptions) {
  const fs::path inside = input.path() / "p1" / "out";
  CommandResult r = runCommand(quote(kBatch) + " " + quote(input.path().string()) + " " + quote(inside.string()));
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("lies inside the input folder"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(inside));

  r = batch("--frobnicate");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("unknown option --frobnicate"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));

  r = batch("--stats s.json");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_FALSE(fs::exists(out));

  for (const char* bad : {"--jobs 0", "--jobs 257", "--min-slices x", "--memory-limit -5", "--export-formats png",
                          "--only", "--probability-output maps", "--probability_output maps", "--probability a,b",
                          "--probability_1 a", "--initial-labels l.nrrd", "--initial_labels l.nrrd"}) {
    r = batch(bad);
    EXPECT_EQ(r.exitCode, 2) << bad << ": " << r.output;
    EXPECT_EQ(r.output.rfind("DSCBatch: error: ", 0), 0u) << bad << ": " << r.output;
    EXPECT_FALSE(fs::exists(out)) << bad;
  }
}

// The Snakemake workflow over the same tree: the same cases segmented, skipped and
// failed as by DSCBatch itself, and the same meshes.
TEST_F(DSCBatch, TheSnakemakeWorkflowGivesWhatTheBatchGives) {
  if (runCommand("snakemake --version").exitCode != 0) GTEST_SKIP() << "snakemake is not installed";
  ASSERT_EQ(batch("").exitCode, 1);
  const fs::path viaSnakemake = output.path() / "snake";
  const std::string snakefile = std::string(DSCSEG_SOURCE_DIR) + "/Utilities/Snakemake/Snakefile";
  const CommandResult r = runCommand(
      "snakemake --quiet -s " + quote(snakefile) + " --cores 2 --directory " + quote(output.path().string()) +
      " --config input=" + quote(input.path().string()) + " output=" + quote(viaSnakemake.string()) +
      " dscbatch=" + quote(kBatch) + " options=--phases=2");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  expectTheSameRun(viaSnakemake);
}

// The same workflow submitted to a single-node SLURM cluster that the test starts
// (Utilities/slurm-local.sh): every case passes through sbatch, the outputs are the
// local run's. Needs root, snakemake, slurm-wlm and munge.
TEST_F(DSCBatch, TheSnakemakeWorkflowRunsOnSlurm) {
  if (::getuid() != 0) GTEST_SKIP() << "starting a SLURM cluster needs root";
  if (runCommand("snakemake --version && command -v sbatch slurmctld munged").exitCode != 0)
    GTEST_SKIP() << "snakemake, slurm-wlm or munge is not installed";
  const std::string source = DSCSEG_SOURCE_DIR;
  const std::string cluster = (output.path() / "slurm").string();
  const std::string env = "DSCSEG_SLURM_DIR=" + quote(cluster) + " ";
  const CommandResult up = runCommand(env + "bash " + quote(source + "/Utilities/slurm-local.sh") + " start");
  if (up.exitCode != 0) GTEST_SKIP() << "no SLURM cluster could be started here: " << up.output;
  struct Stop {
    std::string command;
    ~Stop() { runCommand(command); }
  } stop{env + "bash " + quote(source + "/Utilities/slurm-local.sh") + " stop"};

  ASSERT_EQ(batch("").exitCode, 1);
  const fs::path viaSlurm = output.path() / "slurm-out";
  const CommandResult r = runCommand(
      "SLURM_CONF=" + quote(cluster + "/slurm.conf") + " USER=root snakemake --quiet -s " +
      quote(source + "/Utilities/Snakemake/Snakefile") + " --profile " + quote(source + "/Utilities/Snakemake/slurm") +
      " --directory " + quote(output.path().string()) + " --config input=" + quote(input.path().string()) +
      " output=" + quote(viaSlurm.string()) + " dscbatch=" + quote(kBatch) + " options=--phases=2");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  expectTheSameRun(viaSlurm);
  // The cluster's accounting: the two cases to run went through sbatch (the failed
  // segmentation is a result, not a failed job).
  const std::string jobs = dsc::test::readBytes(cluster + "/jobs.txt");
  std::size_t cases = 0;
  for (std::size_t at = 0; (at = jobs.find("Name=snakejob_case_", at)) != std::string::npos; ++at) ++cases;
  EXPECT_EQ(cases, 2u) << jobs;
  EXPECT_EQ(jobs.find("JobState=FAILED"), std::string::npos) << jobs;
}

// A batch killed (SIGTERM) after its first case finishes, then run again: the cases
// done before are not run again, the rest are, and all end done.
TEST(DSCBatchResume, AKilledBatchFinishesTheRestOnly) {
  dsc::test::TempDir in, outRoot;
  std::vector<std::string> uids;
  for (int k = 0; k < 6; ++k) {
    uids.push_back("1.2.826.0.1.3680043.2.1125.9." + std::to_string(k + 1));
    auto s = series(uids.back(), 16, "s" + std::to_string(k));
    s.columns = s.rows = 32;
    dsc::test::writeSyntheticSeries(in.file("s" + std::to_string(k)), "x", s);
  }
  const fs::path out = outRoot.path() / "o";
  auto dir = [&](const std::string& uid) { return out / "P1" / kStudyA / uid; };
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl(kBatch.c_str(), kBatch.c_str(), in.path().c_str(), out.c_str(), "--quiet", "--phases", "2",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  auto doneCount = [&] {
    int n = 0;
    for (const std::string& uid : uids) n += fs::exists(dir(uid) / ".dscbatch-done");
    return n;
  };
  for (int wait = 0; wait < 12000 && doneCount() == 0; ++wait) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const int doneBefore = doneCount();
  ASSERT_GE(doneBefore, 1);
  if (doneBefore == 6) GTEST_SKIP() << "the batch finished before the kill reached it";
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGTERM) << status;
  std::map<std::string, fs::file_time_type> logs;
  for (const std::string& uid : uids)
    if (fs::exists(dir(uid) / ".dscbatch-done")) logs[uid] = fs::last_write_time(dir(uid) / "case.log");
  for (const std::string& uid : uids) {  // nothing half-written where the kill came
    if (!logs.count(uid)) {
      EXPECT_FALSE(fs::exists(dir(uid) / "mesh.vtu")) << uid;
    }
  }

  const CommandResult r = runCommand(quote(kBatch) + " " + quote(in.path().string()) + " " + quote(out.string()) +
                                     " --phases 2");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("6 cases, " + std::to_string(6 - doneBefore) + " to run"), std::string::npos) << r.output;
  EXPECT_EQ(doneCount(), 6);
  for (const auto& [uid, time] : logs) EXPECT_EQ(fs::last_write_time(dir(uid) / "case.log"), time) << uid;
}

// Each case's memory estimate, which --memory-limit schedules by, follows the options
// that change a run's peak: a finer edge (in voxel lengths, or in mm through the
// series' spacing), the thin-layer refinement and the blur model.
TEST(DSCBatchEstimate, FollowsTheSegmentationOptions) {
  dsc::test::TempDir in, outRoot;
  const std::string uid = "1.2.826.0.1.3680043.2.1125.8.9";
  auto big = series(uid, 64, "big");
  big.columns = big.rows = 128;  // 1 M voxels, 0.5 mm apart in-plane
  dsc::test::writeSyntheticSeries(in.path().string() + "/big", "b", big);
  auto estimateMB = [&](const std::string& name, const std::string& options) {
    const fs::path out = outRoot.path() / name;
    const CommandResult r = runCommand(quote(kBatch) + " " + quote(in.path().string()) + " " + quote(out.string()) +
                                       " --list-only --quiet " + options);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return std::atol(table(out / "inventory.csv")[uid]["estimate_mb"].c_str());
  };
  const long base = estimateMB("base", "");
  EXPECT_GT(base, 200);
  const long fine = estimateMB("fine", "--edge-voxels 1");
  EXPECT_GT(fine, base + 500);  // 700 bytes per voxel more
  // One voxel length of 0.5 x 0.5 x 2 mm voxels: the cube root of their volume, 0.5 mm^3.
  EXPECT_EQ(estimateMB("mm", "--edge-length 0.7937005259840998"), fine);
  EXPECT_EQ(estimateMB("coarse", "--edge-length 3"), base);
  EXPECT_GT(estimateMB("thin", "--thin-layers"), base + 80);
  EXPECT_GT(estimateMB("blur", "--blur 0.5"), base + 10);
  // A volume file by its header, not by its size on disk: a phantom of 96^3 voxels
  // without noise takes a few kilobytes compressed.
  const std::string phantom = dsc::test::binDir() + "/DSCPhantom";
  const std::string volume = (in.path() / "v.nrrd").string();
  ASSERT_EQ(runCommand(quote(phantom) + " --size 96 " + quote(volume) + " " + quote((in.path() / "t.nrrd").string()))
                .exitCode,
            0);
  ASSERT_LT(fs::file_size(volume), 96u * 96 * 96 / 4);
  auto volumeMB = [&](const std::string& name, const std::string& options) {
    const fs::path out = outRoot.path() / name;
    const CommandResult r =
        runCommand(quote(kBatch) + " " + quote(volume) + " " + quote(out.string()) + " --list-only --quiet " + options);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return std::atol(table(out / "inventory.csv")[volume]["estimate_mb"].c_str());
  };
  const long volumeBase = volumeMB("vbase", "");
  const auto listed = table(outRoot.path() / "vbase" / "inventory.csv")[volume];
  EXPECT_EQ(listed.at("size"), "96x96x96");  // from the header, as for a series
  EXPECT_EQ(listed.at("spacing_mm"), "1x1x1");
  EXPECT_GT(volumeMB("vfine", "--edge-voxels 1"), volumeBase + 500 * 96 * 96 * 96 / (1 << 20));
  EXPECT_EQ(volumeMB("vmm", "--edge-length 1"), volumeMB("vfine", "--edge-voxels 1"));  // 1 mm voxels
  // A bad value is refused before anything is listed.
  const CommandResult bad = runCommand(quote(kBatch) + " " + quote(in.path().string()) + " " +
                                       quote((outRoot.path() / "bad").string()) + " --list-only --edge-voxels x");
  EXPECT_EQ(bad.exitCode, 2) << bad.output;
  EXPECT_FALSE(fs::exists(outRoot.path() / "bad" / "inventory.csv"));
}

TEST(DSCBatchList, RunsTheVolumesAListNamesAndRefusesAMissingEntry) {
  dsc::test::TempDir in, outRoot;
  const std::string phantom = dsc::test::binDir() + "/DSCPhantom";
  ASSERT_EQ(runCommand(quote(phantom) + " --size 16 " + quote(in.file("knee.nrrd")) + " " + quote(in.file("t.nrrd")))
                .exitCode,
            0);
  dsc::test::writeBytes(in.file("cases.csv"), "# path,comment\nknee.nrrd,first\n\n");
  const fs::path out = outRoot.path() / "o";
  CommandResult r = runCommand(quote(kBatch) + " " + quote(in.file("cases.csv")) + " " + quote(out.string()) +
                               " --quiet --phases 3");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::is_regular_file(out / "volumes" / "knee" / "mesh.vtu"));
  EXPECT_TRUE(fs::is_regular_file(out / "volumes" / "knee" / ".dscbatch-done"));
  const std::string table = dsc::test::readBytes((out / "summary.csv").string());
  EXPECT_NE(table.find(",done,"), std::string::npos) << table;

  // One volume given as INPUT is a batch of one case.
  const fs::path single = outRoot.path() / "single";
  r = runCommand(quote(kBatch) + " " + quote(in.file("knee.nrrd")) + " " + quote(single.string()) +
                 " --quiet --phases 3");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::is_regular_file(single / "volumes" / "knee" / "mesh.vtu"));
  // A truncated one fails as a case: a one-line error, exit 1, the reason in the summary,
  // no mesh.
  const std::string knee = dsc::test::readBytes(in.file("knee.nrrd"));
  dsc::test::writeBytes(in.file("cut.nrrd"), knee.substr(0, knee.size() / 2));
  const fs::path cut = outRoot.path() / "cut";
  r = runCommand(quote(kBatch) + " " + quote(in.file("cut.nrrd")) + " " + quote(cut.string()) + " --quiet --phases 3");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("DSCBatch: error: 1 of 1 cases failed"), std::string::npos) << r.output;
  EXPECT_NE(dsc::test::readBytes((cut / "summary.csv").string()).find(",failed,"), std::string::npos);
  EXPECT_FALSE(fs::exists(cut / "volumes" / "cut" / "mesh.vtu"));

  dsc::test::writeBytes(in.file("bad.txt"), "knee.nrrd\nmissing.nrrd\n");
  r = runCommand(quote(kBatch) + " " + quote(in.file("bad.txt")) + " " + quote((outRoot.path() / "p").string()));
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("bad.txt:2: "), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(outRoot.path() / "p"));
}

}  // namespace
