// dscseg: the segmentation for Python. A numpy volume (or one probability map per phase)
// in, indexed [k, j, i] as SimpleITK's GetArrayFromImage and nibabel's transposed arrays
// give it; the labelled mesh in physical LPS coordinates, the label map, the
// measurements and the run's statistics out. Defaults and ranges are the library's.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>

#include "dsc/Error.h"
#include "dsc/export/MeshExport.h"
#include "dsc/export/PhasePalette.h"
#include "dsc/image/IntensityRescale.h"
#include "dsc/image/ProbabilityMaps.h"
#include "dsc/mesh/Measures.h"
#include "dsc/orientation/OrientationMaps.h"
#include "dsc/Parallel.h"
#include "dsc/Version.h"
#include "dsc/segmentation/ParameterRanges.h"
#include "dsc/segmentation/PhysicalOutput.h"
#include "dsc/segmentation/Segmentation.h"

namespace py = pybind11;

namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

const dsc::SegmentationParameters kDefaults{};

// Raised when the progress callback returns False.
struct Cancelled : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Ctrl-C and the user's progress callback, heard at each of the library's reports (from
// the thread that released the GIL): the run stops there, and the Python exception (or
// Cancelled) is raised by raiseIfStopped() once the library has returned.
class PythonProgress {
 public:
  explicit PythonProgress(const std::optional<py::function>& callback) : callback_(callback) {}
  // Takes the GIL; false when the run is to stop (a signal, an exception in the
  // callback, or the callback returning False).
  template <typename... Args>
  bool goOn(Args... args) {
    py::gil_scoped_acquire gil;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (callback_) {
        const py::object go = (*callback_)(args...);
        if (!go.is_none() && !go.cast<bool>()) cancelled_ = true;
      }
    } catch (py::error_already_set& e) {
      pending_.emplace(std::move(e));
    }
    return !pending_ && !cancelled_;
  }
  void raiseIfStopped(bool aborted, const char* what) {
    if (pending_) throw std::move(*pending_);
    if (cancelled_ || aborted) throw Cancelled(what);
  }

 private:
  const std::optional<py::function>& callback_;
  std::optional<py::error_already_set> pending_;
  bool cancelled_ = false;
};

// The grid the keywords spacing, origin and direction describe (size from the array).
dsc::ImageGeometry geometryOf(const std::array<double, 3>& spacing, const std::array<double, 3>& origin,
                              const std::array<double, 9>& direction) {
  dsc::ImageGeometry g;
  g.spacing = spacing;
  g.origin = origin;
  g.direction = direction;
  return g;
}

dsc::FloatVolume volumeOf(const FloatArray& a, const dsc::ImageGeometry& g, const char* what) {
  if (a.ndim() != 3) throw py::value_error(std::string(what) + " must be a 3-D array indexed [k, j, i]");
  dsc::FloatVolume v;
  v.geometry = g;
  v.geometry.size = {static_cast<int>(a.shape(2)), static_cast<int>(a.shape(1)), static_cast<int>(a.shape(0))};
  v.voxels.assign(a.data(), a.data() + a.size());
  if (v.voxels.empty()) throw py::value_error(std::string(what) + " is empty");
  return v;
}

// The CLI's checks and rescaling of an intensity image: finite values, some contrast,
// then onto [0, 1] as rescale says: "minmax", "percentile" or "window" (the CLI's
// --rescale, with `window` and `percentiles` as its --window and --percentiles), True for
// "minmax", False for none (the values must then lie in [0, 1] already).
void prepareIntensities(dsc::FloatVolume& v, const py::object& rescale, const std::optional<std::array<double, 2>>& window,
                        const std::array<double, 2>& percentiles) {
  for (float x : v.voxels)
    if (!std::isfinite(x)) throw dsc::InputError("image: NaN or infinite voxels");
  const bool asBool = py::isinstance<py::bool_>(rescale);
  if (!asBool && !py::isinstance<py::str>(rescale))
    throw dsc::ParameterError("rescale: 'minmax', 'percentile', 'window', True or False");
  dsc::RescaleSettings settings;
  if (!asBool) settings.method = dsc::parseRescaleMethod(rescale.cast<std::string>());
  const bool rescaled = !asBool || rescale.cast<bool>();
  const bool windowed = rescaled && settings.method == dsc::RescaleMethod::Window;
  if (window && !windowed) throw dsc::ParameterError("window: only with rescale='window'");
  if (windowed && !window) throw dsc::ParameterError("rescale='window' needs window=(low, high) in the image's units");
  if (!rescaled) {
    const auto [lo, hi] = std::minmax_element(v.voxels.begin(), v.voxels.end());
    if (*lo < 0.0f || *hi > 1.0f) throw dsc::InputError("image: with rescale=False the values must lie in [0, 1]");
    if (!(*hi > *lo)) throw dsc::InputError("image: constant, no contrast to segment");
    return;
  }
  settings.lowPercentile = percentiles[0];
  settings.highPercentile = percentiles[1];
  if (windowed) {
    settings.windowLow = (*window)[0];
    settings.windowHigh = (*window)[1];
  }
  v = dsc::applyWindow(v, dsc::rescaleWindow(v, settings));  // InputError without contrast
}

py::dict measurementsOf(const dsc::Complex& c) {
  py::dict m;
  m["volumes"] = dsc::labelVolumes(c);  // mm^3 per label
  py::list areas;
  for (const dsc::InterfacePatch& p : dsc::interfaceAreas(c)) areas.append(py::make_tuple(p.a, p.b, p.area));
  m["interface_areas"] = areas;  // (a, b, mm^2), a < b
  py::list junctions;
  const std::vector<dsc::JunctionEdge> edges = dsc::junctionEdges(c);  // one sort for both
  for (const dsc::JunctionLine& j : dsc::junctionLengthsByLabels(c, edges))
    junctions.append(py::make_tuple(j.labels, j.length));
  m["junction_lengths"] = junctions;  // (labels meeting, mm)
  m["junction_length"] = dsc::junctionLength(c, edges);
  m["components"] = dsc::componentsPerLabel(c);
  return m;
}

py::dict statsOf(const dsc::SegmentationStats& s) {
  py::dict d;
  d["iterations"] = s.iterations;
  d["converged"] = s.converged;
  d["phases"] = s.phases;
  d["edge_length"] = s.edgeLength;
  d["sampling"] = s.nearestSampling ? "nearest" : "linear";
  d["initial_tetrahedra"] = s.initialTetrahedra;
  d["relabelled"] = s.relabelled;
  d["energy_external"] = s.energyExternal;
  d["energy_internal"] = s.energyInternal;
  d["excluded_voxels"] = s.excludedVoxels;
  d["thin_layer_voxels"] = s.thinLayerVoxels;
  d["ramp_band_voxels"] = s.rampBandVoxels;
  d["seconds_start"] = s.secondsStart;
  d["seconds_forces"] = s.secondsForces;
  d["seconds_mesh"] = s.secondsMesh;
  d["seconds_relabel"] = s.secondsRelabel;
  d["seconds_labelling"] = s.secondsLabelling;
  d["memory_estimate_mb"] = s.memoryEstimateMB;
  d["warnings"] = s.warnings;
  return d;
}

py::dict segment(const py::object& input, int phases, double alpha, double edgeLength, int maxIterations,
                 std::array<double, 3> spacing, std::array<double, 3> origin, std::array<double, 9> direction,
                 const py::object& rescale, const std::optional<std::array<double, 2>>& window,
                 const std::array<double, 2>& percentiles, const std::string& init, bool fairing,
                 const std::string& sampling, int threads, double memoryLimitMB,
                 const std::optional<py::function>& progress, const std::optional<py::array>& initialLabels,
                 double blurSigma, bool thinLayers) {
  const dsc::ImageGeometry g = geometryOf(spacing, origin, direction);
  // An array: intensities. A list or tuple of arrays: one probability map per phase.
  const bool probabilities = py::isinstance<py::list>(input) || py::isinstance<py::tuple>(input);
  std::vector<dsc::FloatVolume> maps;
  dsc::FloatVolume image;
  if (probabilities) {
    for (const py::handle& m : input) maps.push_back(volumeOf(m.cast<FloatArray>(), g, "each probability map"));
    std::vector<const dsc::FloatVolume*> views;
    for (const dsc::FloatVolume& m : maps) views.push_back(&m);
    if (maps.empty()) throw dsc::InputError("the probability model needs at least two maps, one per phase");
    dsc::checkProbabilityMaps(views, maps.front().geometry);
    if (phases != 0 && phases != kDefaults.phases && static_cast<std::size_t>(phases) != maps.size())
      throw dsc::ParameterError("one probability map per phase (phases=" + std::to_string(phases) + ", " +
                                std::to_string(maps.size()) + " maps)");
    phases = static_cast<int>(maps.size());
  } else {
    image = volumeOf(input.cast<FloatArray>(), g, "image");
    prepareIntensities(image, rescale, window, percentiles);
  }
  dsc::SegmentationParameters p;
  p.phases = phases;
  p.alpha = alpha;
  p.blurSigma = blurSigma;
  p.edgeLength = edgeLength;
  p.maxIterations = maxIterations;
  p.interfaceFairing = fairing;
  p.refineThinLayers = thinLayers;
  p.threads = threads;
  p.memoryLimitMB = memoryLimitMB;
  try {
    p.initialisation = dsc::initialisationNamed(init);
  } catch (const dsc::ParameterError& e) {
    throw dsc::ParameterError(std::string("init: ") + e.what());
  }
  try {
    p.sampling = dsc::samplingNamed(sampling);
  } catch (const dsc::ParameterError& e) {
    throw dsc::ParameterError(std::string("sampling: ") + e.what());
  }

  std::vector<std::uint8_t> start;  // initial_labels: whole numbers 0..254 on the image's grid
  if (initialLabels) {
    if (probabilities) throw dsc::ParameterError("initial_labels are for the intensity model, not probability maps");
    if (initialLabels->dtype().kind() != 'i' && initialLabels->dtype().kind() != 'u')
      throw dsc::ParameterError("initial_labels must be an integer array");
    const auto labels = initialLabels->cast<py::array_t<long long, py::array::c_style | py::array::forcecast>>();
    if (labels.ndim() != 3 || labels.shape(0) != image.geometry.size[2] || labels.shape(1) != image.geometry.size[1] ||
        labels.shape(2) != image.geometry.size[0])
      throw dsc::ParameterError("initial_labels must have the image's shape");
    start.reserve(static_cast<std::size_t>(labels.size()));
    for (py::ssize_t i = 0; i < labels.size(); ++i) {
      const long long l = labels.data()[i];
      if (l < 0 || l > 254) throw dsc::ParameterError("initial_labels: " + std::to_string(l) + " is not a label 0..254");
      start.push_back(static_cast<std::uint8_t>(l));
    }
    // The labels' count unless another is asked (3, the default, counts as not asked).
    if (phases == kDefaults.phases) phases = dsc::kAutoPhases;
    p.phases = phases;
  }

  PythonProgress heard(progress);
  const dsc::ProgressCallback report = [&](double fraction, const dsc::IterationReport& r) {
    return heard.goOn(fraction, r.iteration);
  };
  const dsc::ImageGeometry geometry = probabilities ? maps.front().geometry : image.geometry;
  dsc::SegmentationResult r;
  {
    py::gil_scoped_release release;  // long-running and free of Python objects
    // The copies (the volume) become the model's.
    r = probabilities    ? dsc::segmentProbabilities(std::move(maps), p, report)
        : start.empty() ? dsc::segmentIntensity(std::move(image), p, report)
                        : dsc::segmentIntensityFromLabels(std::move(image), std::move(start), {}, p, report);
  }
  heard.raiseIfStopped(r.stats.aborted, "the segmentation was cancelled by the progress callback");

  const dsc::TetMesh m = dsc::physicalTetMesh(r.complex, geometry);
  py::array_t<double> points({static_cast<py::ssize_t>(m.points.size()), py::ssize_t(3)});
  py::array_t<int> tets({static_cast<py::ssize_t>(m.tets.size()), py::ssize_t(4)});
  py::array_t<int> labels(static_cast<py::ssize_t>(m.labels.size()));
  std::copy(&m.points[0][0], &m.points[0][0] + 3 * m.points.size(), points.mutable_data());
  std::copy(&m.tets[0][0], &m.tets[0][0] + 4 * m.tets.size(), tets.mutable_data());
  std::copy(m.labels.begin(), m.labels.end(), labels.mutable_data());
  const auto& size = geometry.size;
  py::array_t<std::uint8_t> labelmap({static_cast<py::ssize_t>(size[2]), static_cast<py::ssize_t>(size[1]),
                                      static_cast<py::ssize_t>(size[0])});
  std::copy(r.voxels.labels.begin(), r.voxels.labels.end(), labelmap.mutable_data());
  py::dict out;
  out["points"] = points;
  out["tetrahedra"] = tets;
  out["labels"] = labels;
  out["labelmap"] = labelmap;
  out["means"] = r.means;
  out["iterations"] = r.stats.iterations;
  out["converged"] = r.stats.converged;
  out["warnings"] = r.stats.warnings;
  out["phases"] = r.stats.phases;
  out["sampling"] = r.stats.nearestSampling ? "nearest" : "linear";
  out["edge_length_used"] = r.stats.edgeLength;
  out["measurements"] = measurementsOf(r.complex);
  out["stats"] = statsOf(r.stats);
  return out;
}

// The TetMesh of a result dict (points, tetrahedra, labels), checked.
dsc::TetMesh meshOf(const py::dict& result, const std::vector<std::string>& phaseNames) {
  for (const char* key : {"points", "tetrahedra", "labels"})
    if (!result.contains(key)) throw py::value_error(std::string("result has no '") + key + "'");
  const auto points = result["points"].cast<py::array_t<double, py::array::c_style | py::array::forcecast>>();
  const auto tets = result["tetrahedra"].cast<py::array_t<int, py::array::c_style | py::array::forcecast>>();
  const auto labels = result["labels"].cast<py::array_t<int, py::array::c_style | py::array::forcecast>>();
  if (points.ndim() != 2 || points.shape(1) != 3) throw py::value_error("points must be an n x 3 array");
  if (tets.ndim() != 2 || tets.shape(1) != 4) throw py::value_error("tetrahedra must be an m x 4 array");
  if (labels.ndim() != 1 || labels.shape(0) != tets.shape(0)) throw py::value_error("one label per tetrahedron");
  dsc::TetMesh m;
  m.points.resize(static_cast<std::size_t>(points.shape(0)));
  std::copy(points.data(), points.data() + points.size(), &m.points[0][0]);
  m.tets.resize(static_cast<std::size_t>(tets.shape(0)));
  std::copy(tets.data(), tets.data() + tets.size(), &m.tets[0][0]);
  for (const auto& t : m.tets)
    for (const int v : t)
      if (v < 0 || static_cast<std::size_t>(v) >= m.points.size()) throw py::value_error("a vertex index out of range");
  m.labels.assign(labels.data(), labels.data() + labels.size());
  for (const int l : m.labels)
    if (l < 0 || l > 255) throw py::value_error("labels must lie in 0..255");
  // Every label named and coloured as the command line does (PhasePalette.h).
  int count = static_cast<int>(phaseNames.size());
  for (const int l : m.labels) count = std::max(count, l + 1);
  m.phases = dsc::defaultPhases(count, phaseNames);
  return m;
}

void writeResult(const py::dict& result, const std::string& path, const std::vector<std::string>& phaseNames) {
  if (!dsc::isSupportedMeshExtension(path))
    throw py::value_error(path + ": unsupported mesh format (use " + dsc::supportedMeshExtensionsText() + ")");
  const dsc::TetMesh m = meshOf(result, phaseNames);
  py::gil_scoped_release release;
  dsc::writeMesh(m, path);
}

py::object toMeshio(const py::dict& result) {
  const py::module_ meshio = py::module_::import("meshio");
  py::list cells;
  cells.append(py::make_tuple("tetra", result["tetrahedra"]));
  py::dict cellData;
  py::list labels;
  labels.append(result["labels"]);
  cellData["labels"] = labels;
  return meshio.attr("Mesh")(result["points"], cells, py::arg("cell_data") = cellData);
}

py::dict rangeDict(const dsc::ParameterRange& r) {
  py::dict d;
  d["minimum"] = r.minimum;
  d["maximum"] = r.maximum;
  d["integer"] = r.integer;
  d["unit"] = r.unit;
  return d;
}

// The orientation-filter maps of a grey image (OrientationMaps.h), for segment().
py::dict orientationMaps(const FloatArray& image, const std::vector<std::array<double, 3>>& directions,
                         const std::vector<double>& angles, int classes, double sigma, double rho,
                         double averaging, std::array<double, 2> plane, const std::string& matrix, double temperature,
                         std::array<double, 3> spacing,
                         std::array<double, 3> origin, std::array<double, 9> direction, int threads,
                         double memoryLimitMB, const std::optional<py::function>& progress) {
  const dsc::FloatVolume v = volumeOf(image, geometryOf(spacing, origin, direction), "image");
  dsc::OrientationParameters p;
  p.directions = directions;
  for (const double a : angles) p.directions.push_back(dsc::inPlaneDirection(a, v.geometry));
  if (!p.directions.empty() && classes != 0)
    throw dsc::ParameterError("give directions or angles, or a number of classes to find, not both");
  p.classes = classes;
  p.sigmaMm = sigma;
  p.rhoMm = rho;
  p.averagingMm = averaging;
  p.planeAlongMm = plane[0];
  p.planeAcrossMm = plane[1];
  p.temperature = temperature;
  p.memoryLimitMB = memoryLimitMB;
  try {
    p.matrix = dsc::matrixPhaseNamed(matrix);
  } catch (const dsc::ParameterError& e) {
    throw dsc::ParameterError(std::string("matrix: ") + e.what());
  }
  // The library stops at an exception from its progress callback.
  struct Stop {};
  PythonProgress heard(progress);
  const auto report = [&](double fraction) {
    if (!heard.goOn(fraction)) throw Stop{};
  };
  dsc::OrientationMaps maps;
  try {
    py::gil_scoped_release release;
    dsc::withThreads(threads, [&] { maps = dsc::orientationProbabilityMaps(v, p, report); });
  } catch (const Stop&) {
  }
  heard.raiseIfStopped(false, "the orientation maps were cancelled by the progress callback");
  py::list arrays;
  const std::vector<py::ssize_t> shape{image.shape(0), image.shape(1), image.shape(2)};
  for (const dsc::FloatVolume& m : maps.maps) {
    py::array_t<float> a(shape);
    std::copy(m.voxels.begin(), m.voxels.end(), a.mutable_data());
    arrays.append(a);
  }
  py::dict out;
  out["maps"] = arrays;
  out["directions"] = maps.directions;
  out["matrix_map"] = maps.matrixMap;
  out["fractions"] = maps.fractions;
  out["sigma"] = maps.sigmaMm;
  out["rho"] = maps.rhoMm;
  out["averaging"] = maps.averagingMm;
  if (maps.planeAlongMm > 0.0)
    out["plane"] = py::make_tuple(maps.planeNormal, maps.planeAlongMm, maps.planeAcrossMm);
  else
    out["plane"] = py::none();
  return out;
}

}  // namespace

PYBIND11_MODULE(dscseg, m) {
  m.doc() = "DSCSeg: multi-phase segmentation of a volume into a labelled tetrahedral mesh";
  m.attr("__version__") = dsc::kVersion;
  const dsc::SegmentationParameters& d = kDefaults;
  static const std::string segmentDoc =
      std::string("Segments image (numpy, indexed [k, j, i]) into `phases` phases (0: chosen from the\n"
                  "count of lowest segmentation energy at this alpha, 2 to ") +
      std::to_string(d.autoMaxPhases) +
      "), or, given a list of arrays, runs the probability\n"
      "model on them (one map per phase, values in [0, 1], on one grid; phases = their\n"
      "number). Returns a dict: points (n x 3, LPS mm), tetrahedra (m x 4, positively\n"
      "oriented), labels (m), labelmap (same shape as image, uint8; 0 = darkest phase),\n"
      "means, iterations, converged, phases, warnings (a lost phase, or means the noise\n"
      "cannot tell apart), sampling and edge_length_used (what the defaults became),\n"
      "measurements (volumes in mm^3 per label, interface_areas as (a, b, mm^2),\n"
      "junction_lengths as (labels, mm), junction_length, components per label) and stats.\n"
      "rescale = minmax, percentile (between the two `percentiles`) or window (a fixed\n"
      "window=(low, high) in the image's units, e.g. Hounsfield units) onto [0, 1], as the\n"
      "command line's --rescale; False: the values must lie in [0, 1] already.\n"
      "edge_length 0 = from the image (2 voxel lengths for a sharp image of low noise, 3\n"
      "otherwise); init = mixture (Gaussian mixture) or otsu; fairing = the final\n"
      "feature-preserving interface fairing; sampling = auto (nearest voxel for sharp\n"
      "images, trilinear for partial-volume ones), linear or nearest; threads = worker\n"
      "threads (0 = all cores; the result is the same for every count); memory_limit_mb =\n"
      "memory the run may reach (0 = what the machine has free; a mesh needing more raises\n"
      "ValueError with its estimate); progress(fraction, iteration) is called as the run\n"
      "goes and stops it by returning False (raising dscseg.Cancelled); Ctrl-C stops it\n"
      "too (KeyboardInterrupt); initial_labels = an integer array of the image's shape\n"
      "to start from instead of init's thresholds, labels 0..N-1 (or 1..N) each on some\n"
      "voxel (a previous segmentation; phases left at 3 or 0 takes N; the result's labels\n"
      "are ordered by their means); blur = the scanner's blur, the standard deviation in mm\n"
      "of a Gaussian point-spread function that the image is compared with the segmentation\n"
      "blurred by (0 = none; intensities only); thin_layers = a finer initial edge (half)\n"
      "around layers of the first classification at most two voxels thick (a coating, a\n"
      "membrane; for sharp images: on blurred scans the bands between phases are thin too).\n"
      "Raises ValueError on bad input.";
  m.def("segment", &segment, py::arg("image"), py::arg("phases") = d.phases, py::arg("alpha") = d.alpha,
        py::arg("edge_length") = d.edgeLength, py::arg("max_iterations") = d.maxIterations,
        py::arg("spacing") = std::array<double, 3>{1, 1, 1}, py::arg("origin") = std::array<double, 3>{0, 0, 0},
        py::arg("direction") = std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1},
        py::arg("rescale") = dsc::rescaleMethodName(dsc::RescaleSettings{}.method), py::arg("window") = py::none(),
        py::arg("percentiles") =
            std::array<double, 2>{dsc::RescaleSettings{}.lowPercentile, dsc::RescaleSettings{}.highPercentile},
        py::arg("init") = dsc::initialisationName(d.initialisation),
        py::arg("fairing") = d.interfaceFairing, py::arg("sampling") = dsc::samplingName(d.sampling), py::arg("threads") = d.threads,
        py::arg("memory_limit_mb") = d.memoryLimitMB, py::arg("progress") = py::none(),
        py::arg("initial_labels") = py::none(), py::arg("blur") = d.blurSigma,
        py::arg("thin_layers") = d.refineThinLayers, segmentDoc.c_str());
  m.def("orientation_maps", &orientationMaps, py::arg("image"),
        py::arg("directions") = std::vector<std::array<double, 3>>{}, py::arg("angles") = std::vector<double>{},
        py::arg("classes") = 0, py::arg("sigma") = 0.0, py::arg("rho") = 0.0,
        py::arg("averaging") = dsc::kDefaultAveraging,
        py::arg("plane") = std::array<double, 2>{dsc::kDefaultAveraging, dsc::kDefaultAveraging},
        py::arg("matrix") = "none",
        py::arg("temperature") = dsc::OrientationParameters{}.temperature,
        py::arg("spacing") = std::array<double, 3>{1, 1, 1}, py::arg("origin") = std::array<double, 3>{0, 0, 0},
        py::arg("direction") = std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1}, py::arg("threads") = 0,
        py::arg("memory_limit_mb") = 0.0, py::arg("progress") = py::none(),
        "Fibre-orientation probability maps of a grey image (numpy, indexed [k, j, i]) by the\n"
        "structure tensor: one map per fibre direction, given as LPS vectors (directions) or as\n"
        "angles in degrees in the plane of the image's first two axes (angles), or `classes`\n"
        "directions found from the data; matrix = none, intensity or anisotropy adds a matrix\n"
        "(resin) map first. sigma and rho: the gradient and integration scales in mm (0 = one\n"
        "and three voxel lengths); averaging: the scale in mm over which the directions' costs\n"
        "are averaged among the fibres (0 = off; default four voxel lengths); plane = (along,\n"
        "across): where the directions lie in one plane, the averaging over `along` mm within it\n"
        "and `across` mm across it instead, `averaging` then only turning it on (along 0 = no\n"
        "plane; default 12 and 2 voxel lengths). Returns a dict: maps (list of float arrays\n"
        "summing to 1 in every voxel; pass it to segment()), directions (LPS unit vectors, one\n"
        "per fibre map), matrix_map (0 or -1), fractions (share of voxels whose largest map is\n"
        "each), sigma, rho, averaging, plane ((normal LPS, along, across) as used, or None).\n"
        "memory_limit_mb: what the maps may take (0 = what the machine has free; more is\n"
        "refused at once).\n"
        "progress(fraction) is called as the work goes and stops it by returning False\n"
        "(raising dscseg.Cancelled); Ctrl-C stops it too (KeyboardInterrupt).\n"
        "Raises ValueError on bad input (a constant image, fewer directions than asked) or\n"
        "parameters.");
  m.def("write", &writeResult, py::arg("result"), py::arg("path"), py::arg("phase_names") = std::vector<std::string>{},
        "Writes the mesh of a segment() result to path, in the format its extension names:\n"
        ".vtu .vtk .msh .inp .mesh .node .feb .xdmf (volume meshes), .vtp .stl .obj\n"
        "(per-phase surfaces), as the command line's --export does. The file appears whole\n"
        "or not at all.");
  m.def("to_meshio", &toMeshio, py::arg("result"),
        "The mesh of a segment() result as a meshio.Mesh (cells 'tetra', cell data 'labels').");
  m.def(
      "defaults",
      [] {
        py::dict out;
        out["phases"] = kDefaults.phases;
        out["alpha"] = kDefaults.alpha;
        out["blur"] = kDefaults.blurSigma;
        out["edge_length"] = kDefaults.edgeLength;
        out["max_iterations"] = kDefaults.maxIterations;
        out["threads"] = kDefaults.threads;
        out["memory_limit_mb"] = kDefaults.memoryLimitMB;
        out["fairing"] = kDefaults.interfaceFairing;
        out["thin_layers"] = kDefaults.refineThinLayers;
        return out;
      },
      "The library's defaults (SegmentationParameters), as segment() uses them.");
  m.def(
      "ranges",
      [] {
        py::dict out;
        out["phases"] = rangeDict(dsc::ranges::phases);
        out["alpha"] = rangeDict(dsc::ranges::alpha);
        out["blur"] = rangeDict(dsc::ranges::blurSigma);
        out["edge_length"] = rangeDict(dsc::ranges::edgeLength);
        out["max_iterations"] = rangeDict(dsc::ranges::maxIterations);
        out["threads"] = rangeDict(dsc::ranges::threads);
        out["memory_limit_mb"] = rangeDict(dsc::ranges::memoryLimitMB);
        return out;
      },
      "The allowed range of each parameter (outside it segment() raises ValueError).");
  py::register_exception<dsc::ParameterError>(m, "ParameterError", PyExc_ValueError);
  py::register_exception<dsc::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<dsc::OutputError>(m, "OutputError", PyExc_OSError);
  py::register_exception<Cancelled>(m, "Cancelled", PyExc_RuntimeError);
}
