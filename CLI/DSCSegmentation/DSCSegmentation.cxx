// DSCSegmentation INPUT OUTPUT.vtu [options]: the project's main program.
// Stages: parse options -> check every output path -> load the input -> (--info:
// report) -> segmentation (itk::DSCSegmentationImageFilter) -> write mesh, exports,
// label map, statistics, measurements, preview, and for 3D Slicer the return parameters. Every file is
// written to a temporary name and renamed. `--xml` prints the Slicer module description;
// SIGTERM/SIGINT/SIGHUP cancel (RunControl.h).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "ErrorReporting.h"
#include "InfoReport.h"
#include "InputLoading.h"
#include "MeasurementsReport.h"
#include "SegmentationOptions.h"
#include "RunControl.h"
#include "SegmentationRun.h"
#include "StatsReport.h"
#include "dsc/image/PhaseCount.h"
#include "dsc/Error.h"
#include "dsc/HeapRetention.h"
#include "dsc/OutputTransaction.h"
#include "OrientationStage.h"
#include "dsc/StagedFile.h"
#include "dsc/export/ColourTable.h"
#include "dsc/export/MeshExport.h"
#include "dsc/export/PhasePalette.h"
#include "dsc/image/OtsuThresholds.h"
#include "dsc/io/ImageWriter.h"
#include "dsc/io/OutputPath.h"
#include "dsc/preview/Preview.h"

namespace {

bool hasSuffix(const std::string& s, const std::string& suffix) {
  return s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The colour table beside a label map: OUT.nrrd -> OUT.ctbl (3D Slicer reads it).
std::string colourTablePath(const std::string& labelmap) {
  std::string stem = labelmap;
  for (const char* ext : {".nii.gz", ".nrrd", ".nhdr", ".nii", ".mha", ".mhd"}) {
    const std::string e(ext);
    if (stem.size() > e.size() && stem.compare(stem.size() - e.size(), e.size(), e) == 0) {
      stem.resize(stem.size() - e.size());
      break;
    }
  }
  return stem + ".ctbl";
}

// The "name = value" lines 3D Slicer reads back after the run (vectors comma-joined),
// written atomically. Names: ParameterTable.cxx, returnParameterTable().
void writeReturnParameters(const std::string& path, const dsc::cli::LoadedInput& input,
                           const dsc::cli::SegmentationOptions& options, const dsc::cli::SegmentationOutput& out) {
  auto joined = [](const std::vector<double>& v) {
    std::ostringstream os;
    os << std::setprecision(10);
    for (std::size_t i = 0; i < v.size(); ++i) os << (i ? "," : "") << v[i];
    return os.str();
  };
  std::vector<double> means(static_cast<std::size_t>(options.phases), 0.0);
  if (!options.probabilityModel())
    for (std::size_t k = 0; k < means.size() && k < out.means.size(); ++k)
      means[k] = input.window.low + out.means[k] * (input.window.high - input.window.low);
  std::vector<double> volumes = out.measures.volumes;
  volumes.resize(static_cast<std::size_t>(options.phases), 0.0);
  std::ostringstream text;
  text << std::setprecision(10);
  text << "phaseMeans = " << joined(means) << "\n";
  text << "phaseVolumes = " << joined(volumes) << "\n";
  text << "iterations = " << out.stats.iterations << "\n";
  text << "finalEnergy = " << out.stats.energyExternal + out.stats.energyInternal << "\n";
  dsc::writeFileAtomically(path, [&](std::ostream& file) { file << text.str(); });
}

int run(int argc, char** argv) {
  using namespace dsc::cli;
  const ParsedCommandLine parsed = parseSegmentationOptions(argc, argv);
  if (parsed.exitNow) return 0;
  SegmentationOptions options = parsed.options;
  const std::vector<std::string> mapPaths =
      options.probabilityOutput.empty() || options.info
          ? std::vector<std::string>{}
          : probabilityOutputPaths(options.probabilityOutput, orientationPhaseCount(options));
  // Every output is checked before any work, so a bad path fails at once.
  if (!options.info) {
    if (!dsc::isSupportedMeshExtension(options.output))
      throw dsc::ParameterError(options.output + ": unsupported mesh format (use " +
                                dsc::supportedMeshExtensionsText() + ")");
    for (const std::string& e : options.exports)
      if (!dsc::isSupportedMeshExtension(e))
        throw dsc::ParameterError(e + ": unsupported mesh format (use " + dsc::supportedMeshExtensionsText() + ")");
    if (!options.labelmap.empty() && !dsc::isSupportedVolumeExtension(options.labelmap))
      throw dsc::ParameterError(options.labelmap + ": unsupported label map format (use .nrrd, .nii, .nii.gz, .mha)");
    if (!options.preview.empty() && !hasSuffix(options.preview, ".png"))
      throw dsc::ParameterError(options.preview + ": the preview is a PNG (use .png)");
  }
  {
    std::vector<dsc::NamedPath> inputs{{"INPUT", options.input}}, outputs;
    for (const std::string& m : options.probability) inputs.push_back({"--probability", m});
    if (!options.initialLabels.empty()) inputs.push_back({"--initial-labels", options.initialLabels});
    if (!options.info) outputs.push_back({"OUTPUT", options.output});
    for (const std::string& e : options.exports) outputs.push_back({"--export", e});
    if (!options.labelmap.empty()) {
      outputs.push_back({"--labelmap", options.labelmap});
      outputs.push_back({"--labelmap's colour table", colourTablePath(options.labelmap)});
    }
    if (!options.stats.empty()) outputs.push_back({"--stats", options.stats});
    if (!options.measurements.empty()) outputs.push_back({"--measurements", options.measurements});
    if (!options.preview.empty()) outputs.push_back({"--preview", options.preview});
    if (!options.returnParameterFile.empty()) outputs.push_back({"--returnparameterfile", options.returnParameterFile});
    for (const std::string& m : mapPaths) outputs.push_back({"--probability-output", m});
    dsc::requireDistinctPaths(inputs, outputs);
  }
  if (!options.output.empty()) dsc::requireWritableOutput(options.output);  // also checked by --info
  for (const std::string& e : options.exports) dsc::requireWritableOutput(e);
  if (!options.labelmap.empty()) dsc::requireWritableOutput(options.labelmap);
  if (!options.stats.empty()) dsc::requireWritableOutput(options.stats);
  if (!options.measurements.empty()) dsc::requireWritableOutput(options.measurements);
  if (!options.preview.empty()) dsc::requireWritableOutput(options.preview);
  if (!options.returnParameterFile.empty()) dsc::requireWritableOutput(options.returnParameterFile);
  for (const std::string& m : mapPaths) {
    dsc::requireWritableOutput(m);
    if (!dsc::isSupportedVolumeExtension(m)) throw dsc::OutputError(m + ": unsupported volume format");
  }

  installCancellation();
  ProgressReporter progress(options.slicerProgress ? ProgressReporter::Mode::Slicer
                            : options.quiet         ? ProgressReporter::Mode::Quiet
                                                    : ProgressReporter::Mode::Human);
  if (!options.info)
    progress.start("Segmenting " + options.input + " into " +
                   (options.phases != dsc::kAutoPhases ? std::to_string(options.phases)
                    : options.initialLabels.empty()    ? std::string("auto")
                                                       : std::string("the initial labels'")) +
                   " phases");
  progress.stage(0.0, 0.05, false);
  LoadedInput input = loadInput(options);
  if (!input.initialLabels.voxels.empty())  // their count
    options.phases = 1 + *std::max_element(input.initialLabels.voxels.begin(), input.initialLabels.voxels.end());
  const auto& series = input.image.info.allSeries;
  if (series.size() > 1 && options.seriesUid.empty() && !options.info && !options.quiet)
    std::cerr << "DSCSegmentation: note: " << series.size() << " series in " << options.input << "; segmenting "
              << input.image.info.series.uid << " (" << input.image.info.series.sliceCount
              << " slices); --info lists them, --series-uid UID chooses another" << std::endl;
  if (options.info) {
    if (options.phases == dsc::kAutoPhases) {  // as the segmentation chooses it
      dsc::SegmentationParameters p;
      p.phases = dsc::kAutoPhases;
      p.alpha = options.alpha;
      p.threads = options.threads;
      const dsc::PhaseCountChoice choice = dsc::automaticPhaseCount(
          input.rescaled, input.padding.found ? input.padding.padded : std::vector<std::uint8_t>{}, p);
      options.phases = choice.phases;
      options.phaseCountCandidates = choice.candidates;
    }
    const std::vector<double> thresholds = dsc::otsuThresholds(input.rescaled, options.phases, 256);
    printInfo(std::cout, input, options, thresholds);
    return 0;
  }
  throwIfCancelled();
  if (options.edgeVoxels > 0.0) {
    const auto& s = input.rescaled.geometry.spacing;
    options.edgeLength = options.edgeVoxels * std::cbrt(s[0] * s[1] * s[2]);
  }

  dsc::OrientationMaps orientation;
  if (options.orientation()) {
    progress.stage(0.05, 0.1, false);
    orientation = makeOrientationMaps(options, input.rescaled, &progress);
    throwIfCancelled();
  }
  // The picture's grey slices, taken now: the run releases the image.
  const dsc::PreviewImage previewImage =
      options.preview.empty() ? dsc::PreviewImage{} : dsc::previewImage(input.rescaled);
  progress.stage(options.orientation() ? 0.1 : 0.05, options.femQuality ? 0.8 : 0.9, true);
  SegmentationOutput out =
      runSegmentation(options, input, &progress, options.orientation() ? &orientation.maps : nullptr, !mapPaths.empty());
  if (options.phases == dsc::kAutoPhases) options.phases = out.stats.phases;
  out.mesh.phases = dsc::defaultPhases(options.phases, options.phaseNames);
  if (options.femQuality) {  // the mesh outputs use the FEM mesh; the label map stays
    progress.stage(0.8, 0.9, false);
    out.fem = runFemPass(options, out.mesh);
    throwIfCancelled();
  }

  // Outputs, only now that the segmentation has finished.
  progress.stage(0.9, 1.0, false);
  const OutputWriting writing;
  // Every file is staged; none replaces an earlier one until all are written.
  dsc::OutputTransaction transaction;
  const std::size_t total = 1 + options.exports.size() + (options.labelmap.empty() ? 0 : 2) +
                            (options.stats.empty() ? 0 : 1) + (options.measurements.empty() ? 0 : 1) +
                            (options.preview.empty() ? 0 : 1) +
                            (options.returnParameterFile.empty() ? 0 : 1) + mapPaths.size();
  std::size_t done = 0;
  auto step = [&] {
    progress.stageProgress(static_cast<double>(++done) / static_cast<double>(total));
    throwIfCancelled();
  };
  dsc::writeMesh(out.mesh, options.output);
  step();
  for (const std::string& e : options.exports) {
    dsc::writeMesh(out.mesh, e);
    step();
  }
  if (!options.labelmap.empty()) {
    dsc::writeVolume(out.labels, options.labelmap);
    step();
    const std::string table = colourTablePath(options.labelmap);
    dsc::writeColourTable(out.mesh.phases, table);
    step();
  }
  if (!options.stats.empty()) {
    writeStatsJson(options.stats, options, out, options.orientation() ? &orientation : nullptr);
    step();
  }
  if (!options.measurements.empty()) {
    writeMeasurementsCsv(options.measurements, options, out.measures);
    step();
  }
  if (!options.preview.empty()) {
    dsc::writePreviewPng(previewImage, out.labels, out.mesh.phases, options.preview);
    step();
  }
  if (!options.returnParameterFile.empty()) {
    writeReturnParameters(options.returnParameterFile, input, options, out);
    step();
  }
  for (std::size_t k = 0; k < mapPaths.size(); ++k) {
    dsc::writeVolume(orientation.maps[k], mapPaths[k]);
    step();
  }
  transaction.commit();
  progress.end();
  for (const std::string& w : out.stats.warnings) std::cerr << "DSCSegmentation: warning: " << w << std::endl;
  if (!options.quiet)
    (options.slicerProgress ? std::cout : std::cerr)
        << "DSCSegmentation: " << out.mesh.tets.size() << " tetrahedra (" << out.stats.initialTetrahedra
        << " initially), " << out.stats.iterations << " iterations, " << out.seconds << " s"
        << (out.fem.applied ? "; FEM pass: " + std::to_string(out.fem.tetrahedraBefore) + " -> " +
                                  std::to_string(out.fem.tetrahedraAfter) + " tetrahedra, min dihedral " +
                                  std::to_string(out.fem.minDihedralAfter) + " deg"
                            : std::string())
        << "; wrote " << options.output << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  dsc::retainFreedHeapMemory();
  return dsc::cli::runGuarded("DSCSegmentation", [&] {
    try {
      return run(argc, argv);
    } catch (const dsc::cli::Cancelled& c) {  // exit status as if the signal had ended it
      if (dsc::cli::claimCancelReport()) dsc::cli::reportError("DSCSegmentation", c.what());
      return 128 + c.signalNumber;
    }
  });
}
