#include "ParameterTable.h"

#include <sstream>

#include "FemStage.h"
#include "Version.h"
#include "dsc/image/IntensityRescale.h"
#include "dsc/image/SeparableFilter.h"
#include "dsc/orientation/OrientationMaps.h"
#include "dsc/segmentation/ParameterRanges.h"
#include "dsc/segmentation/Segmentation.h"

// The walkthrough as installed (CMake defines it from the install prefix).
#ifndef DSCSEG_DOCUMENTATION_URL
#define DSCSEG_DOCUMENTATION_URL "Documentation/Slicer.md"
#endif

namespace dsc::cli {

namespace {

ParameterSpec flagged(const char* group, ParamKind kind, const char* name, const char* flag, const char* label,
                      const std::string& description, const std::string& defaultValue, const char* hint) {
  ParameterSpec p;
  p.group = group;
  p.kind = kind;
  p.name = name;
  p.flag = flag;
  p.label = label;
  p.description = description;
  p.defaultValue = defaultValue;
  p.valueHint = hint;
  return p;
}

ParameterSpec constrained(ParameterSpec p, const std::string& minimum, const std::string& maximum, const char* step) {
  p.hasConstraints = true;
  p.minimum = minimum;
  p.maximum = maximum;
  p.step = step;
  return p;
}

// A choice among `elements`; the first is the default, the value hint lists them all.
ParameterSpec choice(const char* group, const char* name, const char* flag, const char* label,
                     const char* description, std::vector<std::string> elements) {
  std::string hint;
  for (const std::string& e : elements) hint += (hint.empty() ? "" : "|") + e;
  ParameterSpec p = flagged(group, ParamKind::StringEnumeration, name, flag, label, description,
                            elements.front().c_str(), hint.c_str());
  p.elements = std::move(elements);
  return p;
}

// The spellings of a library choice with the library's default first (choice's default).
template <std::size_t N>
std::vector<std::string> defaultFirst(const char* const (&names)[N], const char* defaultName) {
  std::vector<std::string> out{defaultName};
  for (const char* n : names)
    if (out.front() != n) out.push_back(n);
  return out;
}

ParameterSpec fileParam(const char* group, ParamKind kind, const char* name, const char* flag, const char* label,
                        const char* description, const char* channel, const char* type, const char* extensions,
                        const char* hint) {
  ParameterSpec p = flagged(group, kind, name, flag, label, description, "", hint);
  p.channel = channel;
  p.type = type;
  p.fileExtensions = extensions;
  return p;
}

std::vector<ParameterSpec> buildTable() {
  using K = ParamKind;
  std::vector<ParameterSpec> t;

  // Input/output. The two positionals are Slicer's index parameters.
  ParameterSpec input = fileParam("io", K::Image, "inputVolume", "", "Input volume",
                                  "CT or MRI volume: NRRD, NIfTI, MetaImage, TIFF, or a DICOM directory", "input",
                                  "scalar", "", "INPUT");
  input.index = 0;
  input.required = true;
  t.push_back(input);
  ParameterSpec output = fileParam("io", K::Geometry, "outputMesh", "", "Output mesh",
                                   "Labelled tetrahedral mesh (.vtu; cell array 'labels', phases darkest first; "
                                   "other mesh extensions choose other formats)",
                                   "output", "model", ".vtu", "OUTPUT.vtu");
  output.index = 1;
  output.required = false;  // needed but for --info (the parser checks)
  t.push_back(output);
  ParameterSpec labelmap = fileParam("io", K::Image, "outputLabelMap", "labelmap", "Output label map",
                                     "Label map in the input's geometry (uint8, label = phase, 0 = darkest), with a "
                                     "colour table <stem>.ctbl beside it (.nrrd, .nii, .nii.gz, .mha)",
                                     "output", "label", "", "OUT.nrrd");
  labelmap.reference = "inputVolume";
  t.push_back(labelmap);
  ParameterSpec start = fileParam("io", K::Image, "initialLabels", "initial-labels", "Initial labels",
                                  "Label map on the input's grid to start from instead of the thresholds: labels "
                                  "0..N-1, each on some voxel, N the phases (a previous segmentation, or one drawn "
                                  "by hand); the result's labels are ordered by their means (intensity model)",
                                  "input", "label", "", "LABELS.nrrd");
  start.reference = "inputVolume";
  t.push_back(start);
  for (int k = 1; k <= kProbabilitySlots; ++k) {
    const std::string n = std::to_string(k);
    ParameterSpec p;
    p.group = "io";
    p.kind = K::Image;
    p.name = "probabilityMap" + n;
    p.flag = "probability-" + n;
    p.label = "Probability map " + n;
    p.description = "Probability (0..1) of phase " + n +
                    " on the input's grid; two or more maps replace the intensity model (phases = number of maps)";
    p.valueHint = "P" + n;
    p.channel = "input";
    p.type = "scalar";
    t.push_back(p);
  }

  // The segmentation: defaults from SegmentationParameters{}, ranges from ParameterRanges.h.
  const SegmentationParameters defaults;
  const auto bounded = [](ParameterSpec p, const ParameterRange& r, double minimum, const char* step) {
    return constrained(std::move(p), numberText(minimum), numberText(r.maximum), step);
  };
  t.push_back(bounded(flagged("segmentation", K::Integer, "phases", "phases", "Phases",
                              "Number of phases N (" + rangeText(ranges::phases) +
                                  "), or 0 (auto on the command line): chosen from the image, 2 to " +
                                  std::to_string(defaults.autoMaxPhases) +
                                  ", as the count of lowest segmentation energy at this alpha",
                              std::to_string(defaults.phases), "N|auto"),
                      ranges::phases, 0, "1"));
  t.push_back(bounded(flagged("segmentation", K::Double, "alpha", "alpha", "Interface weight (alpha)",
                              "Weight of the interface area in voxel units (" + rangeText(ranges::alpha) +
                                  "): larger values give smoother, simpler interfaces",
                              numberText(defaults.alpha), "A"),
                      ranges::alpha, ranges::alpha.minimum, "0.01"));
  t.push_back(bounded(flagged("segmentation", K::Double, "blur", "blur", "Scanner blur (mm)",
                              "The scanner's blur: standard deviation of a Gaussian point-spread function (" +
                                  rangeText(ranges::blurSigma) + ", at most " +
                                  numberText(kMaxGaussianScaleVoxels) +
                                  " voxel lengths; 0 = none). The image is compared with the segmentation "
                                  "blurred by it, so that a phase thinner than the blur keeps its own mean "
                                  "(intensity images)",
                              numberText(defaults.blurSigma), "SIGMA"),
                      ranges::blurSigma, ranges::blurSigma.minimum, "0.1"));
  t.push_back(bounded(flagged("segmentation", K::Double, "edgeVoxels", "edge-voxels", "Edge length (voxels)",
                              "Initial edge length in voxel lengths (cube root of the voxel volume; " +
                                  rangeText(ranges::edgeVoxels) +
                                  "); 0 = from the image: 2 for a sharp image (no partial volume or blur) whose "
                                  "noise is low against the contrast between phases, 3 otherwise",
                              numberText(defaults.edgeLength), "F"),
                      ranges::edgeVoxels, 0, "0.5"));
  t.push_back(flagged("segmentation", K::Boolean, "thinLayers", "thin-layers", "Refine thin layers",
                      "Halve the initial edge around layers of the first classification (or of the initial "
                      "labels) at most 2 voxels thick, e.g. a coating or a membrane, so that they are in the "
                      "first mesh; elsewhere the edge stays. For sharp images with thin phases; on a blurred "
                      "scan the partial-volume bands between phases are thin too, and refining them costs time",
                      defaults.refineThinLayers ? "true" : "false", ""));
  t.push_back(bounded(flagged("segmentation", K::Integer, "maxIterations", "max-iterations", "Maximum iterations",
                              "Iteration cap (" + rangeText(ranges::maxIterations) + ")",
                              std::to_string(defaults.maxIterations), "N"),
                      ranges::maxIterations, ranges::maxIterations.minimum, "10"));
  t.push_back(bounded(flagged("segmentation", K::Integer, "threads", "threads", "Threads",
                              "Worker threads (0 = all cores; " + rangeText(ranges::threads) +
                                  "); the result is the same for every count",
                              std::to_string(defaults.threads), "N"),
                      ranges::threads, ranges::threads.minimum, "1"));
  t.push_back(bounded(flagged("segmentation", K::Double, "memoryLimit", "memory-limit", "Memory limit (MB)",
                              "Memory the run may reach, in MB (0 = what the machine has free when it starts; " +
                                  rangeText(ranges::memoryLimitMB) +
                                  "); a mesh that would need more is refused at once with its estimate",
                              numberText(defaults.memoryLimitMB), "MB"),
                      ranges::memoryLimitMB, ranges::memoryLimitMB.minimum, "100"));

  // Orientation-filter probability maps.
  t.push_back(constrained(flagged("orientation", K::Integer, "orientationClasses", "orientation",
                                  "Fibre directions to find",
                                  "Segment by fibre orientation: find K fibre directions (1.." +
                                      std::to_string(kMaxOrientationClasses) +
                                      ") in the image (structure tensor) and segment one phase per direction "
                                      "(plus the matrix phase); 0 = off",
                                  "0", "K"),
                          "0", std::to_string(kMaxOrientationClasses), "1"));
  t.push_back(flagged("orientation", K::StringVector, "orientationDirections", "orientation-directions",
                      "Fibre directions",
                      "Segment by fibre orientation along these directions instead of finding them: angles in "
                      "degrees in the plane of the image's first two axes (0,45,90,-45) or LPS vectors x:y:z",
                      "", "D1,D2,..."));
  t.push_back(flagged("orientation", K::DoubleVector, "orientationScales", "orientation-scales",
                      "Orientation scales (mm)",
                      "sigma,rho[,averaging] in mm: the structure tensor's gradient scale (about the noise) "
                      "and integration scale (about the fibre spacing), and the scale over which the "
                      "directions' costs are averaged among the fibres (0 = off; where the directions share "
                      "a plane, the plane's averaging replaces it); default 1, 3 and 4 voxel lengths",
                      "", "sigma,rho[,averaging]"));
  t.push_back(flagged("orientation", K::DoubleVector, "orientationPlane", "orientation-plane",
                      "Averaging in the fibres' plane (mm)",
                      "along,across in mm: where the fibre directions lie in one plane (plies, woven tows), "
                      "the costs are averaged over this much along the plane and this much across it instead "
                      "of the averaging scale every way; 0 = no plane; default 12 and 2 voxel lengths",
                      "", "along,across"));
  t.push_back(choice("orientation", "matrixPhase", "matrix-phase", "Matrix phase",
                     "A phase for the matrix (resin) besides the fibre directions: none, intensity (darker than "
                     "the fibres) or anisotropy (no preferred direction); it is label 0",
                     {"none", "intensity", "anisotropy"}));
  t.push_back(flagged("orientation", K::String, "probabilityOutput", "probability-output",
                      "Probability maps output prefix",
                      "Also write the orientation probability maps, PREFIX1.nrrd, PREFIX2.nrrd, ... in label "
                      "order (PREFIX.nii.gz or .mha choose the format)",
                      "", "PREFIX"));

  // Intensity rescaling (advanced).
  const RescaleSettings rescaleDefaults;
  t.push_back(choice("intensity", "rescale", "rescale", "Rescaling",
                     "Intensities mapped to [0,1]: minmax, percentile (the percentiles below) or window (the "
                     "fixed window below)",
                     {"minmax", "percentile", "window"}));
  t.push_back(flagged("intensity", K::DoubleVector, "window", "window", "Window",
                      "Fixed window lo,hi in input units (e.g. HU) mapped to [0,1], for the window rescaling", "",
                      "lo,hi"));
  t.push_back(flagged("intensity", K::DoubleVector, "percentiles", "percentiles", "Percentiles",
                      "Percentiles lo,hi mapped to [0,1] (default " + numberText(rescaleDefaults.lowPercentile) +
                          "," + numberText(rescaleDefaults.highPercentile) + "), for the percentile rescaling",
                      "", "lo,hi"));

  // Advanced.
  t.push_back(bounded(flagged("advanced", K::Integer, "relabelInterval", "relabel-interval", "Relabel interval",
                              "Relabel tetrahedra every N iterations, 0 = never (" +
                                  rangeText(ranges::relabelInterval) + ")",
                              std::to_string(defaults.relabelInterval), "N"),
                      ranges::relabelInterval, ranges::relabelInterval.minimum, "1"));
  t.push_back(choice("advanced", "init", "init", "Initialisation",
                     "Initial labels from thresholds: mixture (Gaussian mixture) or otsu (multi-level Otsu)",
                     defaultFirst(kInitialisationNames, initialisationName(defaults.initialisation))));
  t.push_back(choice("advanced", "sampling", "sampling", "Image sampling",
                     "How the intensities are read between voxel centres: auto (the nearest voxel where the voxels "
                     "between two phases are of one or the other, a sharp image; trilinear where they mix, partial "
                     "volume), linear or nearest",
                     defaultFirst(kSamplingNames, samplingName(defaults.sampling))));
  t.push_back(flagged("advanced", K::Boolean, "noFairing", "no-fairing", "No interface fairing",
                      "Keep the interface vertices where the iterations left them, without the final "
                      "feature-preserving fairing (bilateral normal filtering) that removes their noise scatter",
                      "false", ""));
  t.push_back(flagged("advanced", K::StringVector, "exportFiles", "export", "Further mesh files",
                      "Comma-separated paths of further mesh files, format by extension: .vtu .vtk .msh (Gmsh) "
                      ".inp (Abaqus) .mesh (Medit) .node (TetGen) .feb (FEBio) .xdmf (dolfinx) .vtp .stl .obj "
                      "(surfaces)",
                      "", "F1,F2,..."));
  t.push_back(fileParam("advanced", K::File, "statsFile", "stats", "Statistics file",
                        "Write statistics (volumes, areas, quality, energy, timings) as JSON", "output", "", ".json",
                        "OUT.json"));
  t.push_back(fileParam("advanced", K::File, "measurementsFile", "measurements", "Measurements table",
                        "Write the materials measurements (phase volumes and fractions, interface areas, specific "
                        "surface areas, junction lengths, components) as CSV: quantity,phases,names,value,unit",
                        "output", "", ".csv", "OUT.csv"));
  t.push_back(flagged("advanced", K::StringVector, "phaseNames", "phase-names", "Phase names",
                      "Phase names in label order (darkest first), comma-separated", "", "N1,N2,..."));
  t.push_back(flagged("advanced", K::Boolean, "femQuality", "fem-quality", "FEM-grade mesh (TetGen)",
                      "Re-mesh every phase with TetGen to a quality bound, keeping the interface triangles exactly; "
                      "the mesh outputs then hold the FEM mesh (needs a build with the TetGen component)",
                      "false", ""));
  t.push_back(bounded(flagged("advanced", K::Double, "femMinDihedral", "fem-min-dihedral",
                              "FEM minimum dihedral angle",
                              "With the FEM-grade mesh: dihedral angle target (TetGen -q; " +
                                  rangeText(ranges::femMinDihedralDegrees) + ": higher targets do not finish)",
                              numberText(FemRemeshParameters{}.minDihedralDegrees), "DEG"),
                      ranges::femMinDihedralDegrees, ranges::femMinDihedralDegrees.minimum, "1"));
  t.push_back(bounded(flagged("advanced", K::Double, "femRadiusEdge", "fem-radius-edge", "FEM radius-edge ratio",
                              "With the FEM-grade mesh: circumradius / shortest edge bound (TetGen -q; " +
                                  rangeText(ranges::femRadiusEdge) + ")",
                              numberText(FemRemeshParameters{}.maxRadiusEdgeRatio), "R"),
                      ranges::femRadiusEdge, ranges::femRadiusEdge.minimum, "0.1"));
  t.push_back(fileParam("advanced", K::File, "previewFile", "preview", "Preview image",
                        "Write a quick-look PNG: axial, coronal and sagittal mid-slices with the phase boundaries",
                        "output", "", ".png", "OUT.png"));

  // Command line only.
  t.push_back(flagged("", K::Boolean, "info", "info", "", "Describe the input and its Otsu thresholds, write nothing",
                      "false", ""));
  t.push_back(flagged("", K::String, "seriesUid", "series-uid", "", "DICOM: SeriesInstanceUID of the series to read",
                      "", "UID"));
  t.push_back(flagged("", K::DoubleVector, "spacing", "spacing",
                      "", "Override the voxel spacing in mm (TIFF has no z spacing)", "", "sx,sy,sz"));
  t.push_back(flagged("", K::Double, "edgeLength", "edge-length", "",
                      "Initial edge length in mm instead of --edge-voxels (default: from the image, 2 or 3 voxel lengths)", "0", "L"));
  t.push_back(flagged("", K::StringVector, "probability", "probability", "",
                      "Probability maps, one per phase, instead of the intensity model (INPUT then only gives the "
                      "geometry check)",
                      "", "P1,P2,..."));
  t.push_back(flagged("", K::Boolean, "quiet", "quiet", "", "No progress display", "false", ""));
  t.push_back(flagged("", K::Boolean, "slicerProgress", "slicer-progress", "",
                      "Progress as 3D Slicer's <filter-progress> tags on stdout (implied by --returnparameterfile)",
                      "false", ""));
  t.push_back(flagged("", K::String, "returnParameterFile", "returnparameterfile", "",
                      "3D Slicer: write the return parameters (phase means, volumes, iterations, energy) to this "
                      "file as 'name = value' lines",
                      "", "FILE"));
  t.push_back(flagged("", K::Boolean, "xml", "xml", "", "Print the 3D Slicer module description (XML) and exit",
                      "false", ""));
  return t;
}

std::string escaped(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

const char* tagOf(ParamKind kind) {
  switch (kind) {
    case ParamKind::Integer: return "integer";
    case ParamKind::Double: return "double";
    case ParamKind::Boolean: return "boolean";
    case ParamKind::String: return "string";
    case ParamKind::StringVector: return "string-vector";
    case ParamKind::DoubleVector: return "double-vector";
    case ParamKind::StringEnumeration: return "string-enumeration";
    case ParamKind::Image: return "image";
    case ParamKind::Geometry: return "geometry";
    case ParamKind::File: return "file";
  }
  return "string";
}

void element(std::ostringstream& os, const char* tag, const std::string& text, const char* indent = "      ") {
  os << indent << '<' << tag << '>' << escaped(text) << "</" << tag << ">\n";
}

}  // namespace

const std::vector<ParameterGroup>& parameterGroups() {
  static const std::vector<ParameterGroup> groups = {
      {"io", "Input/output", "The volume to segment, the mesh and the optional label map and probability maps",
       false},
      {"segmentation", "Segmentation", "The Mumford-Shah model on the Deformable Simplicial Complex", false},
      {"orientation", "Fibre orientation",
       "Probability maps of fibre directions (structure tensor) as the phases, for fibre composites", true},
      {"intensity", "Intensity rescaling", "How input intensities are mapped to [0,1] before the segmentation", true},
      {"advanced", "Advanced", "Relabelling, initialisation and further outputs", true},
  };
  return groups;
}

const std::vector<ParameterSpec>& parameterTable() {
  static const std::vector<ParameterSpec> table = buildTable();
  return table;
}

const std::vector<ReturnParameterSpec>& returnParameterTable() {
  static const std::vector<ReturnParameterSpec> table = {
      {ParamKind::DoubleVector, "phaseMeans", "Phase means",
       "Mean intensity of each phase in input units (e.g. HU; of the intensities clamped to the rescaling window), "
       "darkest first; 0 for probability maps"},
      {ParamKind::DoubleVector, "phaseVolumes", "Phase volumes (mm^3)", "Volume of each phase in the mesh, in mm^3"},
      {ParamKind::Integer, "iterations", "Iterations", "Iterations run"},
      {ParamKind::Double, "finalEnergy", "Final energy", "Mumford-Shah energy at the end (data term + alpha * area)"},
  };
  return table;
}

const ParameterSpec* findParameter(const std::string& flag) {
  for (const ParameterSpec& p : parameterTable())
    if (!p.flag.empty() && p.flag == flag) return &p;
  return nullptr;
}

std::string slicerLongFlag(const std::string& flag) {
  std::string f = flag;
  for (char& c : f)
    if (c == '-') c = '_';
  return f;
}

std::vector<std::string> normaliseLongFlags(int argc, const char* const* argv) {
  std::vector<std::string> out;
  out.reserve(static_cast<std::size_t>(argc) + 1);
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (i == 0 || a.size() < 3 || a.compare(0, 2, "--") != 0) {
      out.push_back(a);
      continue;
    }
    const std::size_t eq = a.find('=');
    std::string flag = a.substr(2, eq == std::string::npos ? std::string::npos : eq - 2);
    for (char& c : flag)
      if (c == '_') c = '-';
    const ParameterSpec* p = findParameter(flag);
    if (!p) {
      out.push_back(a);  // unknown: the parser names it as typed
    } else if (eq == std::string::npos) {
      out.push_back("--" + flag);
    } else if (p->kind == ParamKind::Boolean) {
      out.push_back("--" + flag + a.substr(eq));  // a switch takes no value: refused as typed
    } else {
      out.push_back("--" + flag);  // TCLAP separates a value by a space only
      out.push_back(a.substr(eq + 1));
    }
  }
  return out;
}

std::string moduleDescriptionXml() {
  std::ostringstream os;
  os << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<executable>\n";
  element(os, "category", "Segmentation", "  ");
  element(os, "title", "DSC Segmentation", "  ");
  element(os, "description",
          "Multi-phase segmentation of a CT or MRI volume into a labelled tetrahedral mesh: a piecewise-constant "
          "Mumford-Shah model evolved on a Deformable Simplicial Complex. Outputs a volume mesh (cell array "
          "'labels', phases ordered darkest first), optionally a label map for the Segment Editor, statistics, "
          "FEM exports and a preview image.",
          "  ");
  element(os, "version", kVersion, "  ");
  element(os, "documentation-url", DSCSEG_DOCUMENTATION_URL, "  ");
  element(os, "license", "Apache-2.0", "  ");
  element(os, "contributor", "DSCSeg maintainers", "  ");
  for (const ParameterGroup& g : parameterGroups()) {
    os << "  <parameters" << (g.advanced ? " advanced=\"true\"" : "") << ">\n";
    element(os, "label", g.label, "    ");
    element(os, "description", g.description, "    ");
    for (const ParameterSpec& p : parameterTable()) {
      if (p.group != g.key) continue;
      os << "    <" << tagOf(p.kind);
      if (!p.type.empty()) os << " type=\"" << escaped(p.type) << "\"";
      if (!p.reference.empty()) os << " reference=\"" << escaped(p.reference) << "\"";
      if (!p.fileExtensions.empty()) os << " fileExtensions=\"" << escaped(p.fileExtensions) << "\"";
      os << ">\n";
      element(os, "name", p.name);
      if (p.index >= 0) element(os, "index", std::to_string(p.index));
      else element(os, "longflag", slicerLongFlag(p.flag));
      element(os, "label", p.label);
      element(os, "description", p.description);
      if (!p.channel.empty()) element(os, "channel", p.channel);
      if (!p.defaultValue.empty()) element(os, "default", p.defaultValue);
      for (const std::string& e : p.elements) element(os, "element", e);
      if (p.hasConstraints) {
        os << "      <constraints>\n";
        element(os, "minimum", p.minimum, "        ");
        element(os, "maximum", p.maximum, "        ");
        element(os, "step", p.step, "        ");
        os << "      </constraints>\n";
      }
      os << "    </" << tagOf(p.kind) << ">\n";
    }
    os << "  </parameters>\n";
  }
  os << "  <parameters>\n";
  element(os, "label", "Results", "    ");
  element(os, "description", "What the segmentation found (filled in when it has run)", "    ");
  for (const ReturnParameterSpec& r : returnParameterTable()) {
    os << "    <" << tagOf(r.kind) << ">\n";
    element(os, "name", r.name);
    element(os, "label", r.label);
    element(os, "description", r.description);
    element(os, "channel", "output");
    if (r.kind != ParamKind::DoubleVector) element(os, "default", "0");
    os << "    </" << tagOf(r.kind) << ">\n";
  }
  os << "  </parameters>\n</executable>\n";
  return os.str();
}

}  // namespace dsc::cli
