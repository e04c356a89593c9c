// DSCSegmentation INPUT OUTPUT.vtu [options]: the project's main program.
// Stages: parse options -> check every output path -> load the input -> (--info:
// report) -> segmentation (itk::DSCSegmentationImageFilter) -> write mesh, exports,
// label map, statistics. Every file is written to a temporary name and renamed.
#include <iostream>

#include "ErrorReporting.h"
#include "InfoReport.h"
#include "InputLoading.h"
#include "SegmentationOptions.h"
#include "SegmentationRun.h"
#include "StatsReport.h"
#include "dsc/Error.h"
#include "dsc/export/ColourTable.h"
#include "dsc/export/MeshExport.h"
#include "dsc/export/PhasePalette.h"
#include "dsc/image/OtsuThresholds.h"
#include "dsc/io/ImageWriter.h"
#include "dsc/io/OutputPath.h"

namespace {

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

int run(int argc, char** argv) {
  using namespace dsc::cli;
  const ParsedCommandLine parsed = parseSegmentationOptions(argc, argv);
  if (parsed.exitNow) return 0;
  const SegmentationOptions& options = parsed.options;
  // Every output is checked before any work, so a bad path fails at once.
  if (!options.info) {
    if (!dsc::isSupportedMeshExtension(options.output))
      throw dsc::ParameterError(options.output + ": unsupported mesh format (use .vtu, .vtk, .msh, .inp, .mesh, "
                                                 ".node, .feb, .xdmf, .vtp, .stl or .obj)");
    for (const std::string& e : options.exports)
      if (!dsc::isSupportedMeshExtension(e)) throw dsc::ParameterError(e + ": unsupported mesh format");
    if (!options.labelmap.empty() && !dsc::isSupportedVolumeExtension(options.labelmap))
      throw dsc::ParameterError(options.labelmap + ": unsupported label map format (use .nrrd, .nii, .nii.gz, .mha)");
  }
  dsc::requireWritableOutput(options.output);
  for (const std::string& e : options.exports) dsc::requireWritableOutput(e);
  if (!options.labelmap.empty()) dsc::requireWritableOutput(options.labelmap);
  if (!options.stats.empty()) dsc::requireWritableOutput(options.stats);

  const LoadedInput input = loadInput(options);
  if (options.info) {
    const std::vector<double> thresholds = dsc::otsuThresholds(input.rescaled, options.phases, 256);
    printInfo(std::cout, input, options, thresholds);
    return 0;
  }

  SegmentationOutput out = runSegmentation(options, input);
  out.mesh.phases = dsc::defaultPhases(options.phases, options.phaseNames);
  dsc::writeMesh(out.mesh, options.output);
  for (const std::string& e : options.exports) dsc::writeMesh(out.mesh, e);
  if (!options.labelmap.empty()) {
    dsc::writeVolume(out.labels, options.labelmap);
    dsc::writeColourTable(out.mesh.phases, colourTablePath(options.labelmap));
  }
  if (!options.stats.empty()) writeStatsJson(options.stats, options, out);
  if (!options.quiet)
    std::cerr << "DSCSegmentation: " << out.mesh.tets.size() << " tetrahedra ("
              << out.stats.initialTetrahedra << " initially), " << out.stats.iterations << " iterations, "
              << out.seconds << " s; wrote " << options.output << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return dsc::cli::runGuarded("DSCSegmentation", [&] { return run(argc, argv); });
}
