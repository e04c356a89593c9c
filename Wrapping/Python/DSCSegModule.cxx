// dscseg: the segmentation for Python. A numpy volume in (indexed [k, j, i], as
// SimpleITK's GetArrayFromImage and nibabel's transposed arrays give it), the labelled
// mesh in physical LPS coordinates and the label map out.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "dsc/Error.h"
#include "dsc/image/IntensityRescale.h"
#include "dsc/segmentation/PhysicalOutput.h"
#include "dsc/segmentation/Segmentation.h"

namespace py = pybind11;

namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

py::dict segment(const FloatArray& image, int phases, double alpha, double edgeLength,
                 int maxIterations, std::array<double, 3> spacing, std::array<double, 3> origin,
                 std::array<double, 9> direction, bool rescale, bool fairing,
                 const std::string& sampling, int threads, double memoryLimitMB) {
  if (image.ndim() != 3) throw py::value_error("image must be a 3-D array indexed [k, j, i]");
  dsc::FloatVolume v;
  v.geometry.size = {static_cast<int>(image.shape(2)), static_cast<int>(image.shape(1)),
                     static_cast<int>(image.shape(0))};
  v.geometry.spacing = spacing;
  v.geometry.origin = origin;
  v.geometry.direction = direction;
  v.voxels.assign(image.data(), image.data() + image.size());
  if (v.voxels.empty()) throw py::value_error("image is empty");
  // The CLI's checks and rescaling: finite values, some contrast, min-max onto [0, 1].
  for (float x : v.voxels)
    if (!std::isfinite(x)) throw dsc::InputError("image: NaN or infinite voxels");
  if (rescale) {
    v = dsc::applyWindow(v, dsc::rescaleWindow(v, dsc::RescaleSettings{}));  // InputError without contrast
  } else {
    const auto [lo, hi] = std::minmax_element(v.voxels.begin(), v.voxels.end());
    if (*lo < 0.0f || *hi > 1.0f) throw dsc::InputError("image: with rescale=False the values must lie in [0, 1]");
    if (!(*hi > *lo)) throw dsc::InputError("image: constant, no contrast to segment");
  }
  dsc::SegmentationParameters p;
  p.phases = phases;
  p.alpha = alpha;
  p.edgeLength = edgeLength;
  p.maxIterations = maxIterations;
  p.interfaceFairing = fairing;
  p.threads = threads;
  p.memoryLimitMB = memoryLimitMB;
  if (sampling == "linear") p.sampling = dsc::Sampling::Linear;
  else if (sampling == "nearest") p.sampling = dsc::Sampling::Nearest;
  else if (sampling != "auto") throw py::value_error("sampling must be auto, linear or nearest");
  const dsc::ImageGeometry geometry = v.geometry;
  dsc::SegmentationResult r;
  {
    py::gil_scoped_release release;  // long-running and free of Python objects
    r = dsc::segmentIntensity(std::move(v), p);  // no copy: the volume becomes the model's
  }
  const dsc::TetMesh m = dsc::physicalTetMesh(r.complex, geometry);
  py::array_t<double> points({static_cast<py::ssize_t>(m.points.size()), py::ssize_t(3)});
  py::array_t<int> tets({static_cast<py::ssize_t>(m.tets.size()), py::ssize_t(4)});
  py::array_t<int> labels(static_cast<py::ssize_t>(m.labels.size()));
  std::copy(&m.points[0][0], &m.points[0][0] + 3 * m.points.size(), points.mutable_data());
  std::copy(&m.tets[0][0], &m.tets[0][0] + 4 * m.tets.size(), tets.mutable_data());
  std::copy(m.labels.begin(), m.labels.end(), labels.mutable_data());
  py::array_t<std::uint8_t> labelmap({image.shape(0), image.shape(1), image.shape(2)});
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
  return out;
}

}  // namespace

PYBIND11_MODULE(dscseg, m) {
  m.doc() = "DSCSeg: multi-phase segmentation of a volume into a labelled tetrahedral mesh";
  m.def("segment", &segment, py::arg("image"), py::arg("phases") = 3, py::arg("alpha") = 0.1,
        py::arg("edge_length") = 0.0, py::arg("max_iterations") = 200,
        py::arg("spacing") = std::array<double, 3>{1, 1, 1},
        py::arg("origin") = std::array<double, 3>{0, 0, 0},
        py::arg("direction") = std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1},
        py::arg("rescale") = true, py::arg("fairing") = true, py::arg("sampling") = "auto",
        py::arg("threads") = 0, py::arg("memory_limit_mb") = 0.0,
        "Segments image (numpy, indexed [k, j, i]) into `phases` phases (0: chosen from the\n"
        "image's histogram modes, 2 to 6). Returns a dict:\n"
        "points (n x 3, LPS mm), tetrahedra (m x 4, positively oriented), labels (m),\n"
        "labelmap (same shape as image, uint8; 0 = darkest phase), means, iterations,\n"
        "converged, phases, warnings (a lost phase, or means the noise cannot tell apart),\n"
        "sampling and edge_length_used (what the defaults became). edge_length 0 =\n"
        "from the image (2 voxel lengths for a sharp image of low noise, 3 otherwise); fairing = the final\n"
        "feature-preserving interface fairing; sampling = auto (nearest voxel for sharp\n"
        "images, trilinear for partial-volume ones), linear or nearest; threads = worker threads\n"
        "(0 = all cores; the result is the same for every count); memory_limit_mb = memory\n"
        "the run may reach (0 = what the machine has free; a mesh needing more raises\n"
        "ValueError with its estimate). Raises ValueError on bad input.");
  py::register_exception<dsc::ParameterError>(m, "ParameterError", PyExc_ValueError);
  py::register_exception<dsc::InputError>(m, "InputError", PyExc_ValueError);
}
