// One source of truth: the defaults of SegmentationParameters{} and the ranges of
// ParameterRanges.h are what the library refuses by, what the command line parses and
// prints, what the Slicer module description offers, and what the ITK filter starts with.
#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "FemStage.h"
#include "HelpText.h"
#include "ParameterTable.h"
#include "SegmentationOptions.h"
#include "dsc/Error.h"
#include "dsc/segmentation/ParameterRanges.h"
#include "dsc/segmentation/Segmentation.h"
#include "itkDSCSegmentationImageFilter.h"

namespace {

struct Ranged {
  const char* flag;
  const dsc::ParameterRange* range;
  double defaultValue;
};

const dsc::SegmentationParameters kDefaults;

std::vector<Ranged> rangedParameters() {
  namespace r = dsc::ranges;
  return {{"phases", &r::phases, static_cast<double>(kDefaults.phases)},
          {"alpha", &r::alpha, kDefaults.alpha},
          {"blur", &r::blurSigma, kDefaults.blurSigma},
          {"edge-voxels", &r::edgeVoxels, kDefaults.edgeLength},
          {"max-iterations", &r::maxIterations, static_cast<double>(kDefaults.maxIterations)},
          {"relabel-interval", &r::relabelInterval, static_cast<double>(kDefaults.relabelInterval)},
          {"threads", &r::threads, static_cast<double>(kDefaults.threads)},
          {"memory-limit", &r::memoryLimitMB, kDefaults.memoryLimitMB},
          {"fem-min-dihedral", &r::femMinDihedralDegrees, dsc::FemRemeshParameters{}.minDihedralDegrees},
          {"fem-radius-edge", &r::femRadiusEdge, dsc::FemRemeshParameters{}.maxRadiusEdgeRatio}};
}

// The text between <tag> and </tag> in the first element block of the XML that names
// `flag` as its <longflag>.
std::string xmlValue(const std::string& xml, const std::string& flag, const std::string& tag) {
  const std::size_t at = xml.find("<longflag>" + dsc::cli::slicerLongFlag(flag) + "</longflag>");
  if (at == std::string::npos) return "(no such flag)";
  const std::size_t end = xml.find("</constraints>", at);
  const std::size_t open = xml.find("<" + tag + ">", at);
  if (open == std::string::npos || (end != std::string::npos && open > end)) return "(no " + tag + ")";
  const std::size_t from = open + tag.size() + 2;
  return xml.substr(from, xml.find("</" + tag + ">", from) - from);
}

}  // namespace

TEST(ParameterAgreement, TableAndSlicerXmlCarryTheLibrarysDefaultsAndRanges) {
  const std::string xml = dsc::cli::moduleDescriptionXml();
  for (const Ranged& p : rangedParameters()) {
    const dsc::cli::ParameterSpec* spec = dsc::cli::findParameter(p.flag);
    ASSERT_NE(spec, nullptr) << p.flag;
    EXPECT_DOUBLE_EQ(std::stod(spec->defaultValue), p.defaultValue) << p.flag;
    EXPECT_DOUBLE_EQ(std::stod(xmlValue(xml, p.flag, "default")), p.defaultValue) << p.flag;
    EXPECT_DOUBLE_EQ(std::stod(xmlValue(xml, p.flag, "maximum")), p.range->maximum) << p.flag;
    // The GUI's minimum may be 0 below the range where 0 means "from the image" or "auto".
    const double minimum = std::stod(xmlValue(xml, p.flag, "minimum"));
    EXPECT_TRUE(minimum == p.range->minimum || minimum == 0.0) << p.flag << ": " << minimum;
    EXPECT_NE(spec->description.find(dsc::rangeText(*p.range)), std::string::npos) << spec->description;
  }
}

TEST(ParameterAgreement, CommandLineDefaultsAreTheLibrarys) {
  const char* argv[] = {"DSCSegmentation", "in.nrrd", "out.vtu"};
  const dsc::cli::SegmentationOptions o = dsc::cli::parseSegmentationOptions(3, argv).options;
  EXPECT_EQ(o.phases, kDefaults.phases);
  EXPECT_EQ(o.alpha, kDefaults.alpha);
  EXPECT_EQ(o.blurSigma, kDefaults.blurSigma);
  EXPECT_EQ(o.edgeLength, kDefaults.edgeLength);
  EXPECT_EQ(o.maxIterations, kDefaults.maxIterations);
  EXPECT_EQ(o.relabelInterval, kDefaults.relabelInterval);
  EXPECT_EQ(o.threads, kDefaults.threads);
  EXPECT_EQ(o.memoryLimit, kDefaults.memoryLimitMB);
  EXPECT_EQ(o.fairing, kDefaults.interfaceFairing);
  EXPECT_EQ(o.thinLayers, kDefaults.refineThinLayers);
  EXPECT_EQ(o.initialisation, kDefaults.initialisation);
  EXPECT_EQ(o.sampling, kDefaults.sampling);
}

TEST(ParameterAgreement, CommandLineRefusesWhatTheLibraryRefuses) {
  for (const Ranged& p : rangedParameters()) {
    for (const double v : {p.range->minimum - 1.0, p.range->maximum * 2.0 + 1.0}) {
      if (v == 0.0 || (std::string(p.flag) == "phases" && v < 2)) continue;  // 0 (and auto) mean "from the image"
      const std::string value = std::to_string(v);
      const std::string flag = std::string("--") + p.flag;
      const char* argv[] = {"DSCSegmentation", "in.nrrd", "out.vtu", flag.c_str(), value.c_str()};
      EXPECT_THROW(dsc::cli::parseSegmentationOptions(5, argv), dsc::ParameterError) << flag << " " << value;
    }
  }
}

TEST(ParameterAgreement, LibraryRefusesOutsideTheRanges) {
  dsc::FloatVolume v;
  v.geometry.size = {4, 4, 4};
  v.voxels.assign(64, 0.0f);
  for (std::size_t i = 0; i < 32; ++i) v.voxels[i] = 1.0f;
  const auto refused = [&](dsc::SegmentationParameters p, const dsc::ParameterRange& r) {
    try {
      dsc::segmentIntensity(v, p);
    } catch (const dsc::ParameterError& e) {
      EXPECT_NE(std::string(e.what()).find(dsc::rangeText(r)), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << r.name << ": accepted";
  };
  dsc::SegmentationParameters p;
  p.phases = 256;
  refused(p, dsc::ranges::phases);
  p = {};
  p.alpha = dsc::ranges::alpha.maximum * 1.5;
  refused(p, dsc::ranges::alpha);
  p = {};
  p.blurSigma = -0.5;
  refused(p, dsc::ranges::blurSigma);
  p = {};
  p.edgeLength = -1;
  refused(p, dsc::ranges::edgeLength);
  p = {};
  p.maxIterations = static_cast<int>(dsc::ranges::maxIterations.maximum) + 1;
  refused(p, dsc::ranges::maxIterations);
  p = {};
  p.relabelInterval = -1;
  refused(p, dsc::ranges::relabelInterval);
  p = {};
  p.memoryLimitMB = dsc::ranges::memoryLimitMB.maximum * 2;
  refused(p, dsc::ranges::memoryLimitMB);
  // The open bounds: a time step of 0 and a freeze displacement of 1 are refused.
  p = {};
  p.timeStep = dsc::ranges::timeStep.minimum;
  refused(p, dsc::ranges::timeStep);
  p = {};
  p.freezeDisplacement = dsc::ranges::freezeDisplacement.maximum;
  refused(p, dsc::ranges::freezeDisplacement);
  p = {};
  p.phases = dsc::kAutoPhases;
  p.autoMaxPhases = static_cast<int>(dsc::ranges::autoMaxPhases.maximum) + 1;
  refused(p, dsc::ranges::autoMaxPhases);
}

TEST(ParameterAgreement, RangesPrintTheirOpenBounds) {
  EXPECT_EQ(dsc::rangeText(dsc::ranges::timeStep), "(0, 10]");
  EXPECT_EQ(dsc::rangeText(dsc::ranges::freezeDisplacement), "[0, 1) voxel lengths");
  EXPECT_FALSE(dsc::inRange(dsc::ranges::timeStep, 0.0));
  EXPECT_TRUE(dsc::inRange(dsc::ranges::timeStep, 10.0));
  EXPECT_TRUE(dsc::inRange(dsc::ranges::freezeDisplacement, 0.0));
  EXPECT_FALSE(dsc::inRange(dsc::ranges::freezeDisplacement, 1.0));
}

TEST(ParameterAgreement, ItkFilterStartsFromTheLibrarysDefaults) {
  using Filter = itk::DSCSegmentationImageFilter<itk::Image<float, 3>>;
  auto f = Filter::New();
  EXPECT_EQ(static_cast<int>(f->GetNumberOfPhases()), kDefaults.phases);
  EXPECT_EQ(f->GetAlpha(), kDefaults.alpha);
  EXPECT_EQ(f->GetBlurSigma(), kDefaults.blurSigma);
  EXPECT_EQ(f->GetEdgeLength(), kDefaults.edgeLength);
  EXPECT_EQ(static_cast<int>(f->GetMaximumNumberOfIterations()), kDefaults.maxIterations);
  EXPECT_EQ(static_cast<int>(f->GetRelabelInterval()), kDefaults.relabelInterval);
  EXPECT_EQ(static_cast<int>(f->GetNumberOfThreads()), kDefaults.threads);
  EXPECT_EQ(f->GetMemoryLimit(), kDefaults.memoryLimitMB);
  EXPECT_EQ(f->GetInterfaceFairing(), kDefaults.interfaceFairing);
  EXPECT_EQ(f->GetRefineThinLayers(), kDefaults.refineThinLayers);
}

TEST(ParameterAgreement, HelpListsEveryOptionOnceInItsGroup) {
  std::map<std::string, int> seen;
  for (const dsc::cli::HelpSection& s : dsc::cli::helpSections())
    for (const std::string& flag : s.flags) {
      EXPECT_NE(dsc::cli::findParameter(flag), nullptr) << flag << " is not an option";
      ++seen[flag];
    }
  for (const dsc::cli::ParameterSpec& p : dsc::cli::parameterTable()) {
    if (p.flag.empty()) continue;  // INPUT, OUTPUT
    EXPECT_EQ(seen[p.flag], 1) << "--" << p.flag << " in " << seen[p.flag] << " help sections";
  }
  const std::string text = dsc::cli::helpText("/some/build/path/bin/DSCSegmentation");
  EXPECT_EQ(text.rfind("Usage: DSCSegmentation INPUT OUTPUT.vtu", 0), 0u) << text.substr(0, 80);
  EXPECT_EQ(text.find("/some/build/path"), std::string::npos);
  std::size_t last = 0;
  for (const char* title : {"\nInput:", "\nModel:", "\nMesh:", "\nOutputs:", "\nFEM pass:", "\n3D Slicer", "\nExamples:"}) {
    const std::size_t at = text.find(title);
    EXPECT_NE(at, std::string::npos) << title;
    EXPECT_GT(at, last) << title;
    last = at;
  }
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("  DSCSegmentation", 0) == 0) continue;  // examples may run on
    EXPECT_LE(line.size(), 80u) << line;
  }
}
