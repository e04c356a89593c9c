#include "InfoReport.h"

#include <algorithm>
#include <cmath>
#include <iomanip>

#include "OrientationStage.h"
#include "dsc/image/VolumeStatistics.h"
#include "dsc/segmentation/RunEstimate.h"

namespace dsc::cli {

void printInfo(std::ostream& os, const LoadedInput& input, const SegmentationOptions& options,
               const std::vector<double>& thresholds) {
  const ImageInfo& info = input.image.info;
  const ImageGeometry& g = input.image.volume.geometry;
  const VolumeStatistics stats = computeStatistics(input.image.volume);
  os << std::setprecision(10);
  os << "input:      " << info.path << "\n";
  os << "format:     " << info.format << " (" << info.pixelType << " voxels)\n";
  if (info.format == "DICOM") {
    os << "series:     " << info.series.uid << " \"" << info.series.description << "\" " << info.series.modality << ", "
       << info.series.sliceCount << " slices\n";
    for (const auto& s : info.allSeries) {
      os << "  found:    " << s.uid << " \"" << s.description << "\" " << s.modality << ", " << s.sliceCount << " slices"
         << (s.localizer ? " (localizer)" : "") << "\n";
    }
  }
  os << "size:       " << g.size[0] << " x " << g.size[1] << " x " << g.size[2] << " voxels\n";
  os << "spacing:    " << g.spacing[0] << " " << g.spacing[1] << " " << g.spacing[2] << " mm\n";
  os << "origin:     " << g.origin[0] << " " << g.origin[1] << " " << g.origin[2] << " mm (LPS)\n";
  os << "direction:  " << g.direction[0] << " " << g.direction[1] << " " << g.direction[2] << " / " << g.direction[3]
     << " " << g.direction[4] << " " << g.direction[5] << " / " << g.direction[6] << " " << g.direction[7] << " "
     << g.direction[8] << " (rows)\n";
  os << "range:      " << stats.minimum << " to " << stats.maximum << ", mean " << stats.mean << "\n";
  for (const auto& note : info.notes) os << "note:       " << note << "\n";
  if (input.padding.found)
    os << "padding:    " << input.padding.voxels << " voxels at " << input.padding.value
       << (input.padding.declared ? " (the series' PixelPaddingValue)" : "")
       << " (the next value is " << input.padding.nextValue << "): outside the model\n";
  os << "rescale:    " << rescaleMethodName(options.rescale.method) << ", [" << input.window.low << ", "
     << input.window.high << "] -> [0, 1]\n";
  os << "phases:     " << options.phases;
  if (!options.initialLabels.empty()) os << " (the initial labels, " << options.initialLabels << ")";
  if (!options.phaseCountCandidates.empty()) {
    os << " (auto: the lowest energy at alpha " << options.alpha << ";";
    for (const PhaseCountCandidate& c : options.phaseCountCandidates)
      os << " " << c.phases << ": " << std::fixed << std::setprecision(0) << c.energy << std::defaultfloat
         << std::setprecision(6) << (c.counted ? "" : " (a class empty)");
    os << ")";
  }
  os << "\n";
  if (options.orientation()) {  // the phases are fibre directions: what the maps will be made of
    const OrientationParameters op = orientationParameters(options, g);
    const OrientationScales scales = orientationScales(op, g);
    os << "orientation: ";
    if (op.directions.empty()) {
      os << op.classes << " fibre direction" << (op.classes == 1 ? "" : "s") << " to find";
    } else {
      os << op.directions.size() << " fibre direction" << (op.directions.size() == 1 ? "" : "s") << ":";
      for (const auto& d : op.directions) os << " [" << describeDirection(d, g) << "]";
    }
    os << "; matrix phase " << options.matrixPhase << "; sigma " << scales.sigmaMm << ", rho " << scales.rhoMm
       << ", averaging " << scales.averagingMm << " mm";
    if (scales.averagingMm > 0.0 && scales.planeAlongMm > 0.0)
      os << " (" << scales.planeAlongMm << " along and " << scales.planeAcrossMm
         << " mm across the directions' plane, if they share one)";
    os << "; the maps take up to "
       << std::llround(orientationMemoryBytes(input.image.volume.voxels.size(), orientationPhaseCount(options),
                                              op.membership) / 1e6)
       << " MB while they are made\n";
  } else {
    os << "otsu:      ";
    for (const double t : thresholds) os << " " << t;
    os << " (rescaled);";
    for (const double t : thresholds) os << " " << input.window.low + t * (input.window.high - input.window.low);
    os << " (input units)\n";
  }
  // What a run would take, for a scheduler's request (an upper bound, RunEstimate.h).
  RunEstimateParameters ep;
  ep.edgeVoxels = options.edgeVoxels > 0.0   ? options.edgeVoxels
                  : options.edgeLength > 0.0 ? edgeInVoxelLengths(options.edgeLength, g.spacing)
                                             : 0.0;
  ep.thinLayers = options.thinLayers;
  ep.blurModel = options.blurSigma > 0.0;
  const RunEstimate e = estimateRun(input.image.volume.voxels.size(), ep);
  os << "estimate:   peak memory up to " << e.peakMB << " MB; run time " << e.timeClass << " (about "
     << static_cast<long>(e.seconds + 0.5) << " s on 2 cores for a real scan)\n";
  os.flush();
}

}  // namespace dsc::cli
