// The DSCSegmentation command line: INPUT OUTPUT.vtu [options]. The options are
// described once, in ParameterTable.h; 3D Slicer's command line is the same one.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "dsc/fem/FemRemeshParameters.h"
#include "dsc/image/IntensityRescale.h"
#include "dsc/orientation/OrientationMaps.h"
#include "dsc/segmentation/Segmentation.h"

namespace dsc::cli {

struct SegmentationOptions {
  std::string input;   // image file or DICOM directory
  std::string output;  // mesh file (.vtu)
  bool info = false;   // describe the input and the Otsu thresholds, write nothing
  int phases = SegmentationParameters{}.phases;  // N, 2..255, or 0 (--phases auto) until the run has chosen
  // --info with --phases auto: the counts tried, and phases holds the choice.
  std::vector<PhaseCountCandidate> phaseCountCandidates;
  std::string seriesUid;                        // DICOM: series to read
  RescaleSettings rescale;                      // intensities -> [0,1]
  std::optional<std::array<double, 3>> spacing; // overrides the file's spacing (mm)

  // The segmentation (defaults: dsc::SegmentationParameters; the parser sets them all).
  double alpha = SegmentationParameters{}.alpha;            // interface weight, voxel units
  double blurSigma = SegmentationParameters{}.blurSigma;    // the scanner's blur, mm; 0 = none
  double edgeLength = SegmentationParameters{}.edgeLength;  // mm; 0 = from the image (2 or 3 voxel lengths)
  double edgeVoxels = 0.0;      // --edge-voxels: edge length in voxel lengths (0 = not given)
  int maxIterations = SegmentationParameters{}.maxIterations;
  int threads = SegmentationParameters{}.threads;               // 0 = all cores
  double memoryLimit = SegmentationParameters{}.memoryLimitMB;  // MB; 0 = what the machine has free
  int relabelInterval = SegmentationParameters{}.relabelInterval;
  Initialisation initialisation = SegmentationParameters{}.initialisation;  // --init
  std::string initialLabels;  // --initial-labels: the labelling to start from instead of --init
  bool fairing = SegmentationParameters{}.interfaceFairing;  // interface fairing at the end (--no-fairing turns it off)
  Sampling sampling = SegmentationParameters{}.sampling;  // --sampling (intensity model)
  bool thinLayers = SegmentationParameters{}.refineThinLayers;  // --thin-layers
  std::vector<std::string> probability;  // probability maps, one per phase (instead of intensity)
                                         // (--probability list or --probability-1..6)
  // Orientation-filter maps (OrientationStage.h) instead of the intensity model.
  int orientationClasses = 0;                      // --orientation K: directions to find
  std::vector<std::string> orientationDirections;  // --orientation-directions: angles or x:y:z
  double orientationSigma = 0.0, orientationRho = 0.0;  // --orientation-scales, mm (0 = default)
  double orientationAveraging = kDefaultAveraging;       // its third value, mm (0 = off)
  // --orientation-plane along,across, mm (along 0 = no plane)
  double orientationPlaneAlong = kDefaultAveraging, orientationPlaneAcross = kDefaultAveraging;
  std::string matrixPhase = "none";                // --matrix-phase none|intensity|anisotropy
  std::string probabilityOutput;                   // --probability-output PREFIX
  bool orientation() const { return orientationClasses > 0 || !orientationDirections.empty(); }
  // The probability model: maps given (--probability) or made (--orientation); no phase means.
  bool probabilityModel() const { return !probability.empty() || orientation(); }
  std::string labelmap;         // optional label map output (.nrrd, .nii, .mha)
  std::string stats;            // optional JSON statistics
  std::string measurements;     // optional CSV of the materials measurements
  std::vector<std::string> exports;      // further mesh files (any supported extension)
  std::vector<std::string> phaseNames;   // names of the phases, in label order
  std::string preview;          // optional quick-look PNG
  bool femQuality = false;      // --fem-quality: TetGen FEM-grade re-meshing (FemStage.h)
  double femMinDihedral = FemRemeshParameters{}.minDihedralDegrees;  // degrees, its dihedral-angle target
  double femRadiusEdge = FemRemeshParameters{}.maxRadiusEdgeRatio;   // its radius-edge ratio bound
  bool quiet = false;           // no progress display
  std::string returnParameterFile;  // 3D Slicer's "name = value" results file
  bool slicerProgress = false;  // progress as Slicer's XML tags on stdout (also with a return file)
};

struct ParsedCommandLine {
  SegmentationOptions options;
  bool exitNow = false;  // --help, --version or --xml was printed
};

// Parses and validates argv. "--xml" anywhere prints the Slicer module description to
// stdout and sets exitNow; "--a_b" is read as "--a-b" (see ParameterTable.h). Throws
// ParameterError with a one-line message for an unknown option, a missing argument or
// an invalid value.
ParsedCommandLine parseSegmentationOptions(int argc, const char* const* argv);

}  // namespace dsc::cli
