#include "SegmentationOptions.h"

#include <tclap/CmdLine.h>

#include <iostream>
#include <map>
#include <memory>

#include "CommaList.h"
#include "ErrorReporting.h"
#include "Version.h"
#include "FemStage.h"
#include "HelpText.h"
#include "OrientationStage.h"
#include "ParameterTable.h"
#include "SectionedHelp.h"
#include "dsc/Error.h"
#include "dsc/Parallel.h"
#include "dsc/image/PhaseCount.h"
#include "dsc/segmentation/ParameterRanges.h"

namespace dsc::cli {

namespace {

// --help as HelpText.h writes it (TCLAP's own lists the options unordered, under the
// program's full path).
class GroupedHelp : public TCLAP::StdOutput {
 public:
  void usage(TCLAP::CmdLineInterface& cmd) override { std::cout << helpText(cmd.getProgramName()); }
  void version(TCLAP::CmdLineInterface& cmd) override { printVersion(cmd); }
};

void requireInRange(const ParameterRange& r, double v, const char* option, const char* note) {
  if (!inRange(r, v)) {
    std::ostringstream msg;
    msg << option << ": must be in " << rangeText(r) << note << ", got " << v;
    throw ParameterError(msg.str());
  }
}

// The TCLAP arguments built from the parameter table, looked up by table name.
class TableArguments {
 public:
  explicit TableArguments(TCLAP::CmdLine& cmd) {
    // TCLAP remembers an optional positional (OUTPUT) process-wide and refuses every
    // positional after it, also in the next parse: each parse starts afresh.
    TCLAP::OptionalUnlabeledTracker::alreadyOptional() = false;
    for (const ParameterSpec& p : parameterTable()) {
      std::string help = p.description;
      if (!p.defaultValue.empty() && p.kind != ParamKind::Boolean) help += " (default " + p.defaultValue + ")";
      std::unique_ptr<TCLAP::Arg> arg;
      if (p.index >= 0) {
        arg = std::make_unique<TCLAP::UnlabeledValueArg<std::string>>(p.valueHint, help, p.required, "", p.valueHint);
      } else if (p.kind == ParamKind::Integer) {
        arg = std::make_unique<TCLAP::ValueArg<int>>("", p.flag, help, false, std::stoi(p.defaultValue), p.valueHint);
      } else if (p.kind == ParamKind::Double) {
        arg = std::make_unique<TCLAP::ValueArg<double>>("", p.flag, help, false, std::stod(p.defaultValue),
                                                        p.valueHint);
      } else if (p.kind == ParamKind::Boolean) {
        arg = std::make_unique<TCLAP::SwitchArg>("", p.flag, help, false);
      } else {
        arg = std::make_unique<TCLAP::ValueArg<std::string>>("", p.flag, help, false, p.defaultValue, p.valueHint);
      }
      byName_[p.name] = arg.get();
      args_.push_back(std::move(arg));
    }
    // TCLAP lists the arguments in reverse order of addition; positionals must come in
    // index order (they are first in the table).
    for (auto it = args_.rbegin(); it != args_.rend(); ++it)
      if (!dynamic_cast<TCLAP::UnlabeledValueArg<std::string>*>(it->get())) cmd.add(it->get());
    for (auto& a : args_)
      if (dynamic_cast<TCLAP::UnlabeledValueArg<std::string>*>(a.get())) cmd.add(a.get());
  }

  bool isSet(const std::string& name) const { return arg(name).isSet(); }
  int integer(const std::string& name) const { return as<TCLAP::ValueArg<int>>(name).getValue(); }
  double number(const std::string& name) const { return as<TCLAP::ValueArg<double>>(name).getValue(); }
  bool flag(const std::string& name) const { return as<TCLAP::SwitchArg>(name).getValue(); }
  std::string text(const std::string& name) const {
    if (const auto* u = dynamic_cast<const TCLAP::UnlabeledValueArg<std::string>*>(&arg(name))) return u->getValue();
    return as<TCLAP::ValueArg<std::string>>(name).getValue();
  }

 private:
  TCLAP::Arg& arg(const std::string& name) const {
    const auto it = byName_.find(name);
    if (it == byName_.end()) throw InternalError("parameter table has no '" + name + "'");
    return *it->second;
  }
  template <typename T>
  T& as(const std::string& name) const {
    auto* a = dynamic_cast<T*>(&arg(name));
    if (!a) throw InternalError("parameter '" + name + "' has another type in the table");
    return *a;
  }

  std::vector<std::unique_ptr<TCLAP::Arg>> args_;
  std::map<std::string, TCLAP::Arg*> byName_;
};

// The orientation-filter options: checked here, against the library's own rules, so that
// a bad value is refused before the input is read.
void parseOrientationOptions(const TableArguments& a, SegmentationOptions& o) {
  o.orientationClasses = a.integer("orientationClasses");
  if (o.orientationClasses < 0 || o.orientationClasses > kMaxOrientationClasses)
    throw ParameterError("--orientation: K must be 1.." + std::to_string(kMaxOrientationClasses) + " (0 = off), got " +
                         std::to_string(o.orientationClasses));
  if (a.isSet("orientationDirections")) {
    if (o.orientationClasses > 0) throw ParameterError("--orientation and --orientation-directions exclude each other");
    o.orientationDirections = splitList(a.text("orientationDirections"), "--orientation-directions");
  }
  // Slicer passes every parameter with its default: only other values need an orientation.
  const bool plane = a.isSet("orientationPlane") && !a.text("orientationPlane").empty();
  const bool any = (a.isSet("orientationScales") && !a.text("orientationScales").empty()) || plane ||
                   a.text("matrixPhase") != "none" || !a.text("probabilityOutput").empty();
  if (!o.orientation()) {
    if (any)
      throw ParameterError("--orientation-scales, --orientation-plane, --matrix-phase and --probability-output need "
                           "--orientation K or --orientation-directions");
    return;
  }
  if (!o.probability.empty()) throw ParameterError("--orientation makes the probability maps: --probability excludes it");
  if (a.isSet("orientationScales") && !a.text("orientationScales").empty()) {
    const auto v = parseDoubles(a.text("orientationScales"), 0, "--orientation-scales");
    if (v.size() != 2 && v.size() != 3)
      throw ParameterError("--orientation-scales: give sigma,rho or sigma,rho,averaging in mm");
    if (!(v[0] > 0.0 && v[1] > 0.0 && v[0] < 1e4 && v[1] < 1e4))
      throw ParameterError("--orientation-scales: sigma and rho must be lengths in mm, > 0");
    o.orientationSigma = v[0];
    o.orientationRho = v[1];
    if (v.size() == 3) {
      if (!(v[2] >= 0.0 && v[2] < 1e4))
        throw ParameterError("--orientation-scales: the averaging scale must be a length in mm, >= 0 (0: off)");
      o.orientationAveraging = v[2];
    }
  }
  if (plane) {
    const auto v = parseDoubles(a.text("orientationPlane"), 0, "--orientation-plane");
    if ((v.size() == 1 || v.size() == 2) && v[0] == 0.0) {  // no plane: an across scale is not read
      o.orientationPlaneAlong = 0.0;
    } else {
      if (v.size() != 2) throw ParameterError("--orientation-plane: give along,across in mm, or 0 (no plane)");
      if (!(v[0] > 0.0 && v[1] > 0.0 && v[0] < 1e4 && v[1] <= v[0]))
        throw ParameterError("--orientation-plane: along and across must be lengths in mm, 0 < across <= along < 10^4");
      o.orientationPlaneAlong = v[0];
      o.orientationPlaneAcross = v[1];
    }
  }
  o.matrixPhase = a.text("matrixPhase");
  o.probabilityOutput = a.text("probabilityOutput");
  if (a.isSet("probabilityOutput") && o.probabilityOutput.empty())
    throw ParameterError("--probability-output: give a file prefix");
  // The directions and the rest by the library's rules (identity axes: only their angles matter).
  const OrientationParameters op = orientationParameters(o, ImageGeometry{});
  const int phases = orientationPhaseCount(o);
  if (a.isSet("phases") && o.phases != phases)
    throw ParameterError("--phases: the orientation maps give " + std::to_string(phases) + " phases (" +
                         std::to_string(op.directions.empty() ? op.classes : static_cast<int>(op.directions.size())) +
                         " directions" + (op.matrix == MatrixPhase::None ? "" : " and the matrix") + "), not " +
                         std::to_string(o.phases));
  o.phases = phases;
}

}  // namespace

ParsedCommandLine parseSegmentationOptions(int argc, const char* const* argv) {
  ParsedCommandLine parsed;
  SegmentationOptions& o = parsed.options;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--xml") {  // 3D Slicer asks for the module description
      std::cout << moduleDescriptionXml() << std::flush;
      parsed.exitNow = true;
      return parsed;
    }
  }
  std::vector<std::string> args = normaliseLongFlags(argc, argv);
  // "--phases auto" is the human spelling of Slicer's 0.
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--phases" && i + 1 < args.size() && args[i + 1] == "auto") args[i + 1] = "0";
    if (args[i] == "--phases" && i + 1 < args.size() && args[i + 1].empty())
      throw ParameterError("--phases: give a number of phases N (2..255) or auto");
  }
  TCLAP::CmdLine cmd("Multi-phase segmentation of a CT/MRI volume into a labelled tetrahedral mesh "
                     "(Deformable Simplicial Complex, Mumford-Shah). Also a 3D Slicer CLI module (--xml).",
                     ' ', kVersion);
  cmd.setExceptionHandling(false);
  GroupedHelp help;
  cmd.setOutput(&help);
  TableArguments a(cmd);
  try {
    cmd.parse(args);
  } catch (const TCLAP::ExitException&) {
    parsed.exitNow = true;
    return parsed;
  } catch (const TCLAP::ArgException& e) {
    throw ParameterError(commandLineError(e.error(), e.argId()));
  }

  o.input = a.text("inputVolume");
  o.output = a.text("outputMesh");
  // TCLAP fills an optional positional argument with an unknown option where none is
  // given (INPUT, or OUTPUT with --info).
  for (const std::string* positional : {&o.input, &o.output})
    if (positional->rfind("--", 0) == 0) throw ParameterError("unknown option " + *positional + " (see --help)");
  o.info = a.flag("info");
  if (o.output.empty() && !o.info)
    throw ParameterError("missing OUTPUT.vtu, the mesh to write (--info alone describes the input; see --help)");
  o.phases = a.integer("phases");
  if (o.phases != kAutoPhases && !inRange(ranges::phases, o.phases))
    throw ParameterError("--phases: N must be " + rangeText(ranges::phases) + " or auto, got " + std::to_string(o.phases));
  o.seriesUid = a.text("seriesUid");
  o.rescale.method = parseRescaleMethod(a.text("rescale"));
  if (a.isSet("window")) {
    if (a.isSet("rescale") && o.rescale.method != RescaleMethod::Window) {
      throw ParameterError("--window needs --rescale window");
    }
    o.rescale.method = RescaleMethod::Window;
    const auto v = parseDoubles(a.text("window"), 2, "--window");
    o.rescale.windowLow = v[0];
    o.rescale.windowHigh = v[1];
    if (!(v[0] < v[1])) throw ParameterError("--window: lo must be below hi");
  } else if (o.rescale.method == RescaleMethod::Window) {
    throw ParameterError("--rescale window needs --window lo,hi");
  }
  if (a.isSet("percentiles")) {
    if (a.isSet("rescale") && o.rescale.method != RescaleMethod::Percentile) {
      throw ParameterError("--percentiles needs --rescale percentile");
    }
    if (a.isSet("window")) throw ParameterError("--percentiles and --window exclude each other");
    o.rescale.method = RescaleMethod::Percentile;
    const auto v = parseDoubles(a.text("percentiles"), 2, "--percentiles");
    if (!(v[0] >= 0.0 && v[0] < v[1] && v[1] <= 100.0)) {
      throw ParameterError("--percentiles: need 0 <= lo < hi <= 100");
    }
    o.rescale.lowPercentile = v[0];
    o.rescale.highPercentile = v[1];
  }
  if (a.isSet("spacing")) {
    const auto v = parseDoubles(a.text("spacing"), 3, "--spacing");
    for (const double s : v) {
      if (!(s > 0.0)) throw ParameterError("--spacing: every spacing must be > 0");
    }
    o.spacing = std::array<double, 3>{v[0], v[1], v[2]};
  }
  o.alpha = a.number("alpha");
  requireInRange(ranges::alpha, o.alpha, "--alpha", "");
  o.blurSigma = a.number("blur");
  requireInRange(ranges::blurSigma, o.blurSigma, "--blur", " (0 = none)");
  o.edgeLength = a.number("edgeLength");
  if (a.isSet("edgeLength") && !(o.edgeLength > 0.0 && inRange(ranges::edgeLength, o.edgeLength)))
    throw ParameterError("--edge-length: must be a length in (0, " + numberText(ranges::edgeLength.maximum) + "] mm");
  if (a.isSet("edgeVoxels")) {
    if (a.isSet("edgeLength")) throw ParameterError("--edge-length and --edge-voxels exclude each other");
    o.edgeVoxels = a.number("edgeVoxels");
    if (o.edgeVoxels != 0.0) requireInRange(ranges::edgeVoxels, o.edgeVoxels, "--edge-voxels", " (or 0: from the image)");
  }
  o.threads = a.integer("threads");
  requireInRange(ranges::threads, o.threads, "--threads", " (0 = all cores)");
  o.memoryLimit = a.number("memoryLimit");
  requireInRange(ranges::memoryLimitMB, o.memoryLimit, "--memory-limit", " (0 = what the machine has free)");
  o.maxIterations = a.integer("maxIterations");
  requireInRange(ranges::maxIterations, o.maxIterations, "--max-iterations", "");
  o.relabelInterval = a.integer("relabelInterval");
  requireInRange(ranges::relabelInterval, o.relabelInterval, "--relabel-interval", " (0 = never)");
  try {
    o.initialisation = initialisationNamed(a.text("init"));
  } catch (const ParameterError& e) {
    throw ParameterError(std::string("--init: ") + e.what());
  }
  o.fairing = !a.flag("noFairing");
  o.thinLayers = a.flag("thinLayers");
  try {
    o.sampling = samplingNamed(a.text("sampling"));
  } catch (const ParameterError& e) {
    throw ParameterError(std::string("--sampling: ") + e.what());
  }
  std::vector<std::string> slots;  // --probability-1..6 (the Slicer form), in order, no gaps
  int gap = 0;
  for (int k = 1; k <= kProbabilitySlots; ++k) {
    const bool given =
        a.isSet("probabilityMap" + std::to_string(k)) && !a.text("probabilityMap" + std::to_string(k)).empty();
    if (!given) {
      if (!gap) gap = k;
      continue;
    }
    if (gap)
      throw ParameterError("--probability-" + std::to_string(k) + " given without --probability-" +
                           std::to_string(gap) + ": the maps are phases 1, 2, ... in order");
    slots.push_back(a.text("probabilityMap" + std::to_string(k)));
  }
  if (a.isSet("probability") && !slots.empty())
    throw ParameterError("--probability and --probability-1..6 exclude each other");
  if (a.isSet("probability") || !slots.empty()) {
    o.probability = slots.empty() ? splitList(a.text("probability"), "--probability") : slots;
    if (o.probability.size() < 2) throw ParameterError("--probability: give at least two maps");
    if (a.isSet("phases") && o.phases != kAutoPhases && static_cast<std::size_t>(o.phases) != o.probability.size())
      throw ParameterError("--probability: one map per phase (--phases " + std::to_string(o.phases) + ", " +
                           std::to_string(o.probability.size()) + " maps)");
    o.phases = static_cast<int>(o.probability.size());
  }
  parseOrientationOptions(a, o);
  if (o.blurSigma > 0.0 && o.probabilityModel())
    throw ParameterError("--blur is for the intensity model, not with --probability or --orientation");
  o.initialLabels = a.text("initialLabels");
  if (a.isSet("initialLabels")) {
    if (o.initialLabels.empty()) throw ParameterError("--initial-labels: give a label map");
    if (o.probabilityModel())
      throw ParameterError("--initial-labels is for the intensity model, not with --probability or --orientation");
    // Slicer passes every parameter, --init mixture (the default) too: only another is refused.
    if (o.initialisation != SegmentationParameters{}.initialisation)
      throw ParameterError("--initial-labels replaces --init's thresholds: give one of them");
    if (!a.isSet("phases")) o.phases = kAutoPhases;  // the labels' count
  }
  o.labelmap = a.text("outputLabelMap");
  o.stats = a.text("statsFile");
  o.measurements = a.text("measurementsFile");
  if (a.isSet("exportFiles")) o.exports = splitList(a.text("exportFiles"), "--export");
  if (a.isSet("phaseNames")) {
    o.phaseNames = splitList(a.text("phaseNames"), "--phase-names");
    if (o.phases == kAutoPhases) throw ParameterError("--phase-names: give --phases N with the names");
    if (static_cast<int>(o.phaseNames.size()) != o.phases)
      throw ParameterError("--phase-names: one name per phase (" + std::to_string(o.phases) + ")");
  }
  o.preview = a.text("previewFile");
  o.femQuality = a.flag("femQuality");
  o.femMinDihedral = a.number("femMinDihedral");
  o.femRadiusEdge = a.number("femRadiusEdge");
  requireInRange(ranges::femMinDihedralDegrees, o.femMinDihedral, "--fem-min-dihedral", " (higher targets do not finish)");
  requireInRange(ranges::femRadiusEdge, o.femRadiusEdge, "--fem-radius-edge", "");
  if (o.femQuality && !femQualityAvailable()) throw ParameterError(kFemUnavailableMessage);
  o.quiet = a.flag("quiet");
  o.returnParameterFile = a.text("returnParameterFile");
  // Slicer passes a return file and reads the XML progress; --quiet still silences it.
  o.slicerProgress = a.flag("slicerProgress") || (a.isSet("returnParameterFile") && !o.quiet);
  return parsed;
}

}  // namespace dsc::cli
