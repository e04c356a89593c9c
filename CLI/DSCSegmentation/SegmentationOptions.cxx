#include "SegmentationOptions.h"

#include <tclap/CmdLine.h>

#include "CommaList.h"
#include "dsc/Error.h"

namespace dsc::cli {

ParsedCommandLine parseSegmentationOptions(int argc, const char* const* argv) {
  ParsedCommandLine parsed;
  SegmentationOptions& o = parsed.options;
  TCLAP::CmdLine cmd("Multi-phase segmentation of a CT/MRI volume into a labelled tetrahedral mesh "
                     "(Deformable Simplicial Complex, Mumford-Shah).",
                     ' ', "0.1.0");
  cmd.setExceptionHandling(false);
  TCLAP::UnlabeledValueArg<std::string> input("input", "Input volume: NRRD, NIfTI, MetaImage, TIFF, or a DICOM directory",
                                              true, "", "INPUT", cmd);
  TCLAP::UnlabeledValueArg<std::string> output("output", "Output mesh (.vtu)", true, "", "OUTPUT.vtu", cmd);
  TCLAP::SwitchArg info("", "info", "Describe the input and its Otsu thresholds, write nothing", cmd);
  TCLAP::ValueArg<int> phases("", "phases", "Number of phases N, 2..255 (default 3)", false, 3, "N", cmd);
  TCLAP::ValueArg<std::string> seriesUid("", "series-uid", "DICOM: SeriesInstanceUID of the series to read", false, "",
                                         "UID", cmd);
  TCLAP::ValueArg<std::string> rescale("", "rescale", "Intensity rescaling to [0,1]: minmax (default), percentile, window",
                                       false, "minmax", "minmax|percentile|window", cmd);
  TCLAP::ValueArg<std::string> window("", "window", "Fixed window mapped to [0,1] (input units, e.g. HU)", false, "",
                                      "lo,hi", cmd);
  TCLAP::ValueArg<std::string> percentiles("", "percentiles", "Percentiles mapped to [0,1] (default 0.5,99.5)", false, "",
                                           "lo,hi", cmd);
  TCLAP::ValueArg<std::string> spacing("", "spacing", "Override the voxel spacing in mm (TIFF has no z spacing)", false,
                                       "", "sx,sy,sz", cmd);
  TCLAP::ValueArg<double> alpha("", "alpha", "Weight of the interface area, voxel units (default 0.1)", false, 0.1, "A", cmd);
  TCLAP::ValueArg<double> edgeLength("", "edge-length", "Initial edge length in mm (default: 3 voxel lengths)", false, 0.0,
                                     "L", cmd);
  TCLAP::ValueArg<int> maxIterations("", "max-iterations", "Iteration cap (default 200)", false, 200, "N", cmd);
  TCLAP::ValueArg<int> relabelInterval("", "relabel-interval", "Relabel tetrahedra every N iterations, 0 = never (default 5)",
                                       false, 5, "N", cmd);
  TCLAP::ValueArg<std::string> init("", "init", "Initial labels: mixture (default) or otsu", false, "mixture",
                                    "mixture|otsu", cmd);
  TCLAP::ValueArg<std::string> probability("", "probability",
                                           "Probability maps, one per phase, instead of the intensity model "
                                           "(INPUT then only gives the geometry check)",
                                           false, "", "P1,P2,...", cmd);
  TCLAP::ValueArg<std::string> labelmap("", "labelmap", "Write the label map (.nrrd, .nii, .nii.gz, .mha)", false, "",
                                        "OUT.nrrd", cmd);
  TCLAP::ValueArg<std::string> stats("", "stats", "Write statistics as JSON", false, "", "OUT.json", cmd);
  TCLAP::ValueArg<std::string> exports("", "export", "Further mesh files, comma-separated (.vtu .vtk .msh .inp .mesh "
                                       ".node .feb .xdmf .vtp .stl .obj)", false, "", "F1,F2,...", cmd);
  TCLAP::ValueArg<std::string> phaseNames("", "phase-names", "Phase names in label order (darkest first)", false, "",
                                          "N1,N2,...", cmd);
  TCLAP::SwitchArg quiet("", "quiet", "No progress display", cmd);
  try {
    cmd.parse(argc, argv);
  } catch (const TCLAP::ExitException&) {
    parsed.exitNow = true;
    return parsed;
  } catch (const TCLAP::ArgException& e) {
    throw ParameterError(e.argId().empty() || e.argId() == " " ? e.error() : e.error() + " (" + e.argId() + ")");
  }

  o.input = input.getValue();
  o.output = output.getValue();
  o.info = info.getValue();
  o.phases = phases.getValue();
  if (o.phases < 2 || o.phases > 255) {
    throw ParameterError("--phases: N must be 2..255, got " + std::to_string(o.phases));
  }
  o.seriesUid = seriesUid.getValue();
  o.rescale.method = parseRescaleMethod(rescale.getValue());
  if (window.isSet()) {
    if (rescale.isSet() && o.rescale.method != RescaleMethod::Window) {
      throw ParameterError("--window needs --rescale window");
    }
    o.rescale.method = RescaleMethod::Window;
    const auto v = parseDoubles(window.getValue(), 2, "--window");
    o.rescale.windowLow = v[0];
    o.rescale.windowHigh = v[1];
    if (!(v[0] < v[1])) throw ParameterError("--window: lo must be below hi");
  } else if (o.rescale.method == RescaleMethod::Window) {
    throw ParameterError("--rescale window needs --window lo,hi");
  }
  if (percentiles.isSet()) {
    if (rescale.isSet() && o.rescale.method != RescaleMethod::Percentile) {
      throw ParameterError("--percentiles needs --rescale percentile");
    }
    if (window.isSet()) throw ParameterError("--percentiles and --window exclude each other");
    o.rescale.method = RescaleMethod::Percentile;
    const auto v = parseDoubles(percentiles.getValue(), 2, "--percentiles");
    if (!(v[0] >= 0.0 && v[0] < v[1] && v[1] <= 100.0)) {
      throw ParameterError("--percentiles: need 0 <= lo < hi <= 100");
    }
    o.rescale.lowPercentile = v[0];
    o.rescale.highPercentile = v[1];
  }
  if (spacing.isSet()) {
    const auto v = parseDoubles(spacing.getValue(), 3, "--spacing");
    for (const double s : v) {
      if (!(s > 0.0)) throw ParameterError("--spacing: every spacing must be > 0");
    }
    o.spacing = std::array<double, 3>{v[0], v[1], v[2]};
  }
  o.alpha = alpha.getValue();
  if (!(o.alpha >= 0.0 && o.alpha <= 1e3)) throw ParameterError("--alpha: must be in [0, 1000]");
  o.edgeLength = edgeLength.getValue();
  if (edgeLength.isSet() && !(o.edgeLength > 0.0 && o.edgeLength < 1e6))
    throw ParameterError("--edge-length: must be a positive length in mm");
  o.maxIterations = maxIterations.getValue();
  if (o.maxIterations < 0 || o.maxIterations > 100000)
    throw ParameterError("--max-iterations: must be in 0..100000");
  o.relabelInterval = relabelInterval.getValue();
  if (o.relabelInterval < 0 || o.relabelInterval > 100000)
    throw ParameterError("--relabel-interval: must be in 0..100000");
  if (init.getValue() == "otsu") o.otsuInit = true;
  else if (init.getValue() != "mixture") throw ParameterError("--init: mixture or otsu, got " + init.getValue());
  if (probability.isSet()) {
    o.probability = splitList(probability.getValue(), "--probability");
    if (o.probability.size() < 2) throw ParameterError("--probability: give at least two maps");
    if (phases.isSet() && static_cast<std::size_t>(o.phases) != o.probability.size())
      throw ParameterError("--probability: one map per phase (--phases " + std::to_string(o.phases) + ")");
    o.phases = static_cast<int>(o.probability.size());
  }
  o.labelmap = labelmap.getValue();
  o.stats = stats.getValue();
  if (exports.isSet()) o.exports = splitList(exports.getValue(), "--export");
  if (phaseNames.isSet()) {
    o.phaseNames = splitList(phaseNames.getValue(), "--phase-names");
    if (static_cast<int>(o.phaseNames.size()) != o.phases)
      throw ParameterError("--phase-names: one name per phase (" + std::to_string(o.phases) + ")");
  }
  o.quiet = quiet.getValue();
  return parsed;
}

}  // namespace dsc::cli
