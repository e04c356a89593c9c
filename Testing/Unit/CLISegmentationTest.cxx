// The main job end to end through the executable: a rotated anisotropic phantom in, the
// Slicer mesh, further exports, the label map (in the input's exact geometry) with its
// colour table, the statistics and the measurements table out.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "PaddedCtPhantom.h"
#include "TestSupport.h"
#include "dsc/io/ImageWriter.h"
#include "dsc/io/ImageReader.h"

namespace {

using dsc::test::runCommand;

const std::string kSegmentation = dsc::test::binDir() + "/DSCSegmentation";
const std::string kPhantom = dsc::test::binDir() + "/DSCPhantom";

std::string quote(const std::string& s) { return "'" + s + "'"; }

TEST(CLISegmentation, WritesMeshLabelMapStatsAndExports) {
  dsc::test::TempDir dir;
  const std::string image = dir.file("phantom.nrrd"), truth = dir.file("truth.nrrd");
  const auto made = runCommand(quote(kPhantom) + " --size 40,36,32 --spacing 0.8,0.9,1.2 --origin 10,-5,3 " +
                               "--direction 0,1,0,-1,0,0,0,0,1 --noise-variance 0.01 " + quote(image) + " " +
                               quote(truth));
  ASSERT_EQ(made.exitCode, 0) << made.output;
  const std::string mesh = dir.file("out.vtu"), labels = dir.file("labels.nrrd"), stats = dir.file("stats.json");
  const std::string measurements = dir.file("measurements.csv");
  const auto run = runCommand(quote(kSegmentation) + " " + quote(image) + " " + quote(mesh) + " --labelmap " +
                              quote(labels) + " --stats " + quote(stats) + " --measurements " + quote(measurements) + " --export " +
                              quote(dir.file("out.msh") + "," + dir.file("out.inp")) +
                              " --phase-names air,tissue,bone --quiet");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  for (const char* f : {"out.vtu", "out.msh", "out.inp", "labels.nrrd", "labels.ctbl", "stats.json", "measurements.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir.file(f))) << f;

  const dsc::LoadedImage in = dsc::readImage(image), lab = dsc::readImage(labels), gt = dsc::readImage(truth);
  EXPECT_EQ(lab.volume.geometry.size, in.volume.geometry.size);
  EXPECT_EQ(lab.volume.geometry.spacing, in.volume.geometry.spacing);
  EXPECT_EQ(lab.volume.geometry.origin, in.volume.geometry.origin);
  EXPECT_EQ(lab.volume.geometry.direction, in.volume.geometry.direction);
  long ok = 0;
  for (std::size_t v = 0; v < gt.volume.voxels.size(); ++v) ok += lab.volume.voxels[v] == gt.volume.voxels[v];
  EXPECT_GE(static_cast<double>(ok) / gt.volume.voxels.size(), 0.97);

  std::ifstream js(stats);
  std::stringstream text;
  text << js.rdbuf();
  for (const char* key : {"\"iterations\"", "\"volume_mm3\"", "\"interface_area_mm2\"", "\"dihedral_degrees\"",
                          "\"energy\"", "\"tissue\"", "\"seconds\"", "\"start\"", "\"memory_estimate_mb\"",
                          "\"total_volume_mm3\"",
                          "\"specific_surface_area_per_phase_volume_per_mm\"",
                          "\"specific_surface_area_per_total_volume_per_mm\"", "\"junctions\"",
                          "\"key\": \"0-1-2\"", "\"fairing\": true", "\"moved_vertices\"",
                          "\"warnings\": []"})
    EXPECT_NE(text.str().find(key), std::string::npos) << key;

  // The measurements table: every quantity, fractions summing to one, the phantom's
  // triple line (air, tissue and bone meet), and the same junction length as the JSON.
  std::ifstream csv(measurements);
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  EXPECT_EQ(line, "quantity,phases,names,value,unit");
  std::map<std::string, double> value;  // "quantity phases" -> value
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) f.push_back(cell);
    ASSERT_EQ(f.size(), 5u) << line;
    value[f[0] + " " + f[1]] = std::stod(f[3]);
  }
  for (const char* key : {"total_volume ", "volume 0", "volume_fraction 2", "interface_area 0-1", "interface_area 1-2",
                          "specific_surface_area_per_phase_volume 1", "specific_surface_area_per_total_volume 1",
                          "components 2", "junction_length 0-1-2", "total_junction_length "})
    EXPECT_EQ(value.count(key), 1u) << key;
  EXPECT_NEAR(value["volume_fraction 0"] + value["volume_fraction 1"] + value["volume_fraction 2"], 1.0, 1e-6);
  EXPECT_GT(value["junction_length 0-1-2"], 0.0);
  EXPECT_NEAR(value["specific_surface_area_per_phase_volume 1"] * value["volume 1"],
              value["specific_surface_area_per_total_volume 1"] * value["total_volume "], 1e-6 * value["volume 1"]);
  const std::string junctionKey = "\"junction_length_mm\": ";
  const std::size_t at = text.str().find(junctionKey);
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(std::stod(text.str().substr(at + junctionKey.size())), value["total_junction_length "],
              1e-6 * value["total_junction_length "]);

  // The independent checker, where the shared tools are present (a rotated mesh does not
  // tile an axis-aligned box in LPS, so it checks orientation and conformity here).
  const std::string checker = dsc::test::dataDir() + "/../tools/meshcheck.py";
  if (std::filesystem::exists(checker) && std::filesystem::exists("/usr/bin/python3")) {
    const auto check = runCommand("/usr/bin/python3 " + quote(checker) + " " + quote(mesh));
    EXPECT_EQ(check.output.find("not positively oriented"), std::string::npos) << check.output;
    EXPECT_EQ(check.output.find("more than two"), std::string::npos) << check.output;
  }
}

// Fibre orientation as the phases: the laminate phantom, in a rotated frame, segmented
// along the ply directions given as angles in the image's plane; the maps written by
// --probability-output partition 1 and the plies come out where they are.
TEST(CLISegmentation, OrientationMapsSegmentTheLaminatesPlies) {
  dsc::test::TempDir dir;
  const std::string image = dir.file("laminate.nrrd"), truth = dir.file("truth.nrrd");
  const auto made = runCommand(quote(kPhantom) + " --layout laminate --size 64 --noise-variance 0.01 " +
                               "--direction 0,1,0,-1,0,0,0,0,1 " + quote(image) + " " + quote(truth));
  ASSERT_EQ(made.exitCode, 0) << made.output;
  const std::string mesh = dir.file("plies.vtu"), labels = dir.file("plies.nrrd");
  const auto run = runCommand(quote(kSegmentation) + " " + quote(image) + " " + quote(mesh) +
                              // Slicer's spelling of the flags, as the module passes them.
                              " --orientation_directions 0,45,90,-45 --matrix_phase intensity --labelmap " +
                              quote(labels) + " --probability_output " + quote(dir.file("p")) + " --stats " +
                              quote(dir.file("plies.json")) + " --returnparameterfile " +
                              quote(dir.file("return.txt")) + " --quiet");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  std::vector<dsc::LoadedImage> maps;
  for (int k = 1; k <= 5; ++k) maps.push_back(dsc::readImage(dir.file("p" + std::to_string(k) + ".nrrd")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("p6.nrrd")));
  const dsc::LoadedImage gt = dsc::readImage(truth), lab = dsc::readImage(labels);
  double worst = 0.0;
  for (std::size_t v = 0; v < gt.volume.voxels.size(); ++v) {
    double sum = 0.0;
    for (const auto& m : maps) sum += m.volume.voxels[v];
    worst = std::max(worst, std::abs(sum - 1.0));
  }
  EXPECT_LT(worst, 1e-5);
  EXPECT_EQ(maps[0].volume.geometry.direction, gt.volume.geometry.direction);
  long ok = 0;
  for (std::size_t v = 0; v < gt.volume.voxels.size(); ++v) ok += lab.volume.voxels[v] == gt.volume.voxels[v];
  EXPECT_GE(static_cast<double>(ok) / gt.volume.voxels.size(), 0.85);
  // The stats name the probability model (no phase means) and what the filter used: its
  // scales, the plane of the plies its averaging was flattened to (the image's i-j plane,
  // normal to LPS z) and the directions, the first the image's first axis, (0, -1, 0) LPS here.
  std::ifstream js(dir.file("plies.json"));
  const std::string text((std::istreambuf_iterator<char>(js)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"model\": \"probability\""), std::string::npos) << text;
  EXPECT_NE(text.find("\"mean\": null"), std::string::npos) << text;
  EXPECT_EQ(text.find("\"mean\": 0,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"orientation\": {\"sigma_mm\": 1, \"rho_mm\": 3, \"averaging_mm\": 4, \"plane\": "
                      "{\"normal_lps\": [0, 0, 1], \"along_mm\": 12, \"across_mm\": 2}, \"matrix_label\": 0"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("{\"label\": 1, \"lps\": [0, 1, 0]}"), std::string::npos) << text;
  EXPECT_NE(text.find("{\"label\": 4, \"lps\": ["), std::string::npos) << text;
  // Slicer's return parameters: probability maps have no phase means (0 each).
  std::ifstream rp(dir.file("return.txt"));
  const std::string returned((std::istreambuf_iterator<char>(rp)), std::istreambuf_iterator<char>());
  EXPECT_NE(returned.find("phaseMeans = 0,0,0,0,0\n"), std::string::npos) << returned;
  // --info names what the maps will be made of, not the intensity thresholds.
  const auto info = runCommand(quote(kSegmentation) + " " + quote(image) + " " + quote(mesh) +
                               " --orientation-directions 0,45,90,-45 --matrix-phase intensity --info");
  ASSERT_EQ(info.exitCode, 0) << info.output;
  EXPECT_NE(info.output.find("orientation: 4 fibre directions: [0.0 deg in the i-j plane]"), std::string::npos)
      << info.output;
  EXPECT_NE(info.output.find("matrix phase intensity; sigma 1, rho 3, averaging 4 mm (12 along and 2 mm across the "
                             "directions' plane, if they share one)"),
            std::string::npos)
      << info.output;
  EXPECT_EQ(info.output.find("otsu:"), std::string::npos) << info.output;
}

// A 24^3 phantom of low noise (sharp), segmented with `options`; returns --stats' JSON.
class CLIStats : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(runCommand(quote(kPhantom) + " --size 24 --noise-variance 0.01 " + quote(image) + " " +
                         quote(dir.file("truth.nrrd"))).exitCode,
              0);
  }
  std::string statsOf(const std::string& options) {
    const std::string stats = dir.file("stats.json");
    const auto run = runCommand(quote(kSegmentation) + " " + quote(image) + " " + quote(dir.file("out.vtu")) + " " +
                                options + " --stats " + quote(stats) + " --quiet");
    EXPECT_EQ(run.exitCode, 0) << run.output;
    std::ifstream js(stats);
    std::stringstream text;
    text << js.rdbuf();
    return text.str();
  }
  dsc::test::TempDir dir;
  std::string image = dir.file("phantom.nrrd");
};

TEST_F(CLIStats, NoFairingLeavesTheInterfaceAsTheIterationsLeftIt) {
  const std::string text = statsOf("--no-fairing");
  EXPECT_NE(text.find("\"fairing\": false"), std::string::npos);
  EXPECT_NE(text.find("\"moved_vertices\": 0,"), std::string::npos) << text;
}

TEST_F(CLIStats, SayWhatTheImageMadeOfTheDefaults) {
  const std::string sharp = statsOf("");  // a sharp phantom of low noise
  EXPECT_NE(sharp.find("\"sampling\": \"auto\""), std::string::npos) << sharp;
  EXPECT_NE(sharp.find("\"sampling\": \"nearest\", \"edge_length_mm\": 2}"), std::string::npos) << sharp;
  EXPECT_NE(sharp.find("\"mixedness\": "), std::string::npos) << sharp;
  EXPECT_EQ(sharp.find("\"mixedness\": null"), std::string::npos) << "measured on this image: " << sharp;
  const std::string forced = statsOf("--sampling linear --edge-voxels 3");
  EXPECT_NE(forced.find("\"sampling\": \"linear\", \"edge_length_mm\": 3}"), std::string::npos) << forced;
}

// --thin-layers reaches the model: the phantom's slab, about one voxel thick at 24^3, is
// refined around, and the stats say so.
TEST_F(CLIStats, ThinLayersReachTheModelAndTheStats) {
  const std::string plain = statsOf("");
  const std::string refined = statsOf("--thin-layers");
  EXPECT_NE(plain.find("\"thin_layers\": false"), std::string::npos) << plain;
  EXPECT_NE(plain.find("\"thin_layer_voxels\": 0,"), std::string::npos) << plain;
  EXPECT_NE(refined.find("\"thin_layers\": true"), std::string::npos) << refined;
  EXPECT_EQ(refined.find("\"thin_layer_voxels\": 0,"), std::string::npos) << refined;
  EXPECT_NE(refined.find("\"thin_layer_voxels\": "), std::string::npos) << refined;
}

// --blur reaches the model: the stats name it, and the phases' means move (the model
// compares the image with the blurred segmentation).
TEST_F(CLIStats, BlurReachesTheModelAndTheStats) {
  const std::string plain = statsOf("");
  const std::string blurred = statsOf("--blur 0.8");
  EXPECT_NE(plain.find("\"blur_mm\": 0,"), std::string::npos) << plain;
  EXPECT_NE(blurred.find("\"blur_mm\": 0.8,"), std::string::npos) << blurred;
  const auto means = [](const std::string& text) {
    std::string all;
    for (std::size_t at = text.find("\"mean\": "); at != std::string::npos; at = text.find("\"mean\": ", at + 1))
      all += text.substr(at, text.find(',', at) - at) + " ";
    return all;
  };
  EXPECT_FALSE(means(plain).empty()) << plain;
  EXPECT_NE(means(plain), means(blurred));
}

TEST(CLISegmentation, UnwritableMeasurementsFailBeforeAnyWork) {
  dsc::test::TempDir dir;
  const std::string image = dir.file("phantom.nrrd");
  ASSERT_EQ(runCommand(quote(kPhantom) + " --size 16,16,16 " + quote(image) + " " + quote(dir.file("t.nrrd"))).exitCode, 0);
  const auto run = runCommand(quote(kSegmentation) + " " + quote(image) + " " + quote(dir.file("out.vtu")) +
                              " --measurements /nonexistent/dir/m.csv");
  EXPECT_NE(run.exitCode, 0);
  EXPECT_NE(run.output.find("/nonexistent/dir/m.csv"), std::string::npos) << run.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out.vtu")));
}

TEST(CLISegmentation, UnwritableOutputFailsBeforeAnyWork) {
  dsc::test::TempDir dir;
  const std::string image = dir.file("phantom.nrrd");
  ASSERT_EQ(runCommand(quote(kPhantom) + " --size 16,16,16 " + quote(image) + " " + quote(dir.file("t.nrrd"))).exitCode, 0);
  const auto run = runCommand(quote(kSegmentation) + " " + quote(image) + " " + quote(dir.file("out.vtu")) +
                              " --labelmap /nonexistent/dir/l.nrrd");
  EXPECT_NE(run.exitCode, 0);
  EXPECT_NE(run.output.find("/nonexistent/dir/l.nrrd"), std::string::npos) << run.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out.vtu")));
}

}  // namespace

// --initial-labels: the run starts from the label map (here the truth), takes its count
// of phases and says so in the stats and --info.
TEST_F(CLIStats, InitialLabelsStartTheRun) {
  const std::string truth = dir.file("truth.nrrd");
  const std::string text = statsOf("--initial-labels " + quote(truth));
  EXPECT_NE(text.find("\"parameters\": {\"phases\": 3,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"init\": \"labels\", \"initial_labels\": \"" + truth + "\""), std::string::npos) << text;
  const auto info = runCommand(quote(kSegmentation) + " " + quote(image) + " " + quote(dir.file("out.vtu")) +
                               " --initial-labels " + quote(truth) + " --info");
  ASSERT_EQ(info.exitCode, 0) << info.output;
  EXPECT_NE(info.output.find("phases:     3 (the initial labels, " + truth + ")"), std::string::npos) << info.output;
  // The map is read as the input is (--spacing overrides both).
  const auto spaced = runCommand(quote(kSegmentation) + " " + quote(image) + " " + quote(dir.file("out.vtu")) +
                                 " --spacing 0.7,0.7,0.9 --quiet --initial-labels " + quote(truth));
  EXPECT_EQ(spaced.exitCode, 0) << spaced.output;
  // A label map written as NIfTI (single precision) and read back lies on the same grid.
  const std::string odd = dir.file("odd.nrrd"), nifti = dir.file("labels.nii.gz");
  ASSERT_EQ(runCommand(quote(kPhantom) + " --size 16 --spacing 0.7,0.3,1.1 --origin -12.3,4.1,100.7 " + quote(odd) +
                       " " + quote(dir.file("odd_truth.nrrd"))).exitCode,
            0);
  const auto wrote = runCommand(quote(kSegmentation) + " " + quote(odd) + " " + quote(dir.file("out.vtu")) +
                                " --quiet --labelmap " + quote(nifti));
  ASSERT_EQ(wrote.exitCode, 0) << wrote.output;
  const auto back = runCommand(quote(kSegmentation) + " " + quote(odd) + " " + quote(dir.file("out.vtu")) +
                               " --quiet --initial-labels " + quote(nifti));
  EXPECT_EQ(back.exitCode, 0) << back.output;
}

// Probability maps written as NIfTI (single precision) on an odd grid are on the input's
// grid, and are read as the input is (--spacing overrides both).
TEST(CLISegmentation, ProbabilityMapsOnTheInputsGridUpToRounding) {
  dsc::test::TempDir dir;
  const std::string image = dir.file("odd.nrrd"), truth = dir.file("odd_truth.nrrd");
  ASSERT_EQ(runCommand(quote(kPhantom) + " --size 16 --spacing 0.7,0.3,1.1 --origin -12.3,4.1,100.7 " + quote(image) +
                       " " + quote(truth)).exitCode,
            0);
  const dsc::FloatVolume labels = dsc::readImage(truth).volume;
  std::string list;
  for (int k = 0; k < 3; ++k) {
    dsc::FloatVolume map;
    map.geometry = labels.geometry;
    for (const float l : labels.voxels) map.voxels.push_back(l == static_cast<float>(k) ? 0.8f : 0.1f);
    const std::string path = dir.file("p" + std::to_string(k) + ".nii.gz");
    dsc::writeVolume(map, path);
    list += (k ? "," : "") + path;
  }
  for (const char* extra : {"", " --spacing 1,1,1"}) {
    const auto run = runCommand(quote(kSegmentation) + " " + quote(image) + " " + quote(dir.file("out.vtu")) +
                                " --quiet --probability " + quote(list) + extra);
    EXPECT_EQ(run.exitCode, 0) << extra << ": " << run.output;
  }
}

// --phases auto reads three phases off the three-phase phantom and says what it read.
TEST_F(CLIStats, PhasesAutoFindsThePhantomsThreePhases) {
  const std::string text = statsOf("--phases auto");
  EXPECT_NE(text.find("\"parameters\": {\"phases\": 3,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"phase_count\": {\"phases\": 3, \"candidates\": [{\"phases\": 2,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"label\": 2"), std::string::npos) << text;
  EXPECT_EQ(text.find("\"label\": 3"), std::string::npos) << text;
}

// A CT whose reconstruction circle is padded with -1500 HU: the padding is found, left out
// of the rescaling and of the model, and said so.
TEST(CLIPadding, CtPaddingIsFoundAndLeftOutOfTheModel) {
  dsc::test::TempDir dir;
  const dsc::test::PaddedCt ct = dsc::test::paddedCtPhantom();
  const std::string image = dir.file("ct.nrrd"), labels = dir.file("labels.nrrd"), stats = dir.file("stats.json");
  dsc::writeVolume(ct.hu, image);
  const auto info = runCommand(quote(kSegmentation) + " " + quote(image) + " " + quote(dir.file("o.vtu")) + " --info");
  ASSERT_EQ(info.exitCode, 0) << info.output;
  EXPECT_NE(info.output.find("padding:"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find(" at -1500 "), std::string::npos) << info.output;
  const auto run = runCommand(quote(kSegmentation) + " " + quote(image) + " " + quote(dir.file("o.vtu")) + " --labelmap " +
                              quote(labels) + " --stats " + quote(stats) + " --quiet");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  long padded = 0;
  for (auto p : ct.padded) padded += p;
  std::ifstream js(stats);
  std::stringstream text;
  text << js.rdbuf();
  EXPECT_NE(text.str().find("\"excluded_voxels\": " + std::to_string(padded) + ","), std::string::npos) << text.str();
  const dsc::LoadedImage lab = dsc::readImage(labels);
  long right = 0, inside = 0;
  for (std::size_t v = 0; v < ct.padded.size(); ++v)
    if (!ct.padded[v]) {
      ++inside;
      right += lab.volume.voxels[v] == static_cast<float>(ct.truth.voxels[v]);
    }
  EXPECT_GT(static_cast<double>(right) / inside, 0.98);
}

// A temporary file left by a killed run (its process gone) is removed by the next run on
// the same output; one of a live process is not.
TEST(CLILeftovers, DeadWritersTemporaryFilesAreRemoved) {
  dsc::test::TempDir dir;
  const std::string image = dir.file("p.nrrd");
  ASSERT_EQ(runCommand(quote(kPhantom) + " --size 12 " + quote(image) + " " + quote(dir.file("t.nrrd"))).exitCode, 0);
  const std::string dead = dir.file(".out.vtu.dscseg-tmp-4194303-0");  // above any pid in use here
  const std::string live = dir.file(".out.vtu.dscseg-tmp-" + std::to_string(::getpid()) + "-7");
  std::ofstream(dead) << "partial";
  std::ofstream(live) << "in progress";
  const auto run = runCommand(quote(kSegmentation) + " " + quote(image) + " " + quote(dir.file("out.vtu")) + " --quiet");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_FALSE(std::filesystem::exists(dead));
  EXPECT_TRUE(std::filesystem::exists(live));
  EXPECT_TRUE(std::filesystem::exists(dir.file("out.vtu")));
}
