// CGAL's Mesh_3 (what users run today after a voxel segmentation)
// on the ground-truth label map of the 100^3 three-phase DSCPhantom, against DSCSeg on
// the same phantom, by the same measures: tetrahedra, points, dihedral range, time, and
// interface accuracy (correct voxels; distance of interface vertices to the analytic
// surfaces). Needs CGAL (Debian: libcgal-dev); built only when CMake finds it.
// Usage: DSCCgalMeshBenchmark [size=100] [levels=5]
// levels: how many of the five Mesh_3 settings (coarse to fine) to run; three more runs
// follow (no cell-size bound at two settings, and Lloyd + ODT at one).
// Usage: DSCCgalMeshBenchmark labels FILE: Mesh_3 on a label map file, every label meshed,
// with the criteria of the voxel pipeline in DSCSegmentationBenchmark speed (facet angle
// 30, radius-edge 3, size 3 mm); prints one line "tetrahedra N points N dihedral A-B
// seconds S" (S: building the domain and make_mesh_3).
//
// Mesh_3 input: the ground-truth labels as an in-memory CGAL::Image_3 (spacing and origin
// of the phantom), padded by one voxel of value 0 on every side so that the meshed box
// ends half a voxel outside the outer voxel centres, as DSCSeg's box does.
// CGAL::Labeled_mesh_domain_3 treats value 0 as outside, so two variants:
//   - "phases 1-2": the labels as they are; the background (phase 0) is not meshed, as a
//     user who meshes the label map directly gets. Its voxels count as label 0 when not
//     covered, and facets between a phase and the unmeshed region are 0|k interfaces.
//   - "all phases": label + 1 in the image, so the background is meshed too (like DSCSeg,
//     which tiles the whole box); the 12 box edges are given to Mesh_3 as polyline
//     features, and facets on the box (subdomain | outside) are not interfaces.
// CGAL 5.5 (Debian 12) has no feature detection for images, so the phantom's triple lines
// are not protected (a user would need to trace them); make_mesh_3's defaults are kept:
// perturb and exude on, Lloyd and ODT off; one extra run adds Lloyd and ODT.
//
// Measures, the same code for every mesh:
//   - correct voxels: dsc::rasterizeLabelsCounted (each voxel centre gets the label of the
//     tetrahedron containing it; uncovered centres get 0) against the ground truth;
//   - interface vertices: every vertex of a triangle between two different phases, once,
//     with the distance rule of DSCSurfaceDistanceBenchmark: the minimum over the phases k
//     of its interface triangles of |Phantom::signedDistance(p, k)|; "max rule" is the
//     maximum over the same phases;
//   - dihedral angles over all six angles of every tetrahedron of the mesh.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Image_3.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_domain_with_polyline_features_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/make_mesh_3.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "InterfaceDistances.h"
#include "dsc/HeapRetention.h"
#include "dsc/export/LabelRasterizer.h"
#include "dsc/io/ImageReader.h"
#include "dsc/segmentation/PhysicalOutput.h"
#include "dsc/mesh/Geometry.h"
#include "dsc/phantom/DefaultPhantom.h"
#include "dsc/phantom/GeneratePhantom.h"
#include "dsc/segmentation/Segmentation.h"

using namespace dsc;

namespace {

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using ImageDomain = CGAL::Labeled_mesh_domain_3<K>;
using Domain = CGAL::Mesh_domain_with_polyline_features_3<ImageDomain>;
using Tr = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr, Domain::Corner_index, Domain::Curve_index>;
using Criteria = CGAL::Mesh_criteria_3<Tr>;

// One Mesh_3 setting. facet_angle 25 and cell_radius_edge_ratio 3 throughout (CGAL's
// usual values; Delaunay refinement terminates for angles up to 30).
struct Setting {
  const char* name;
  double facetSize, facetDistance, cellSize;  // mm; cellSize 0 = no bound; facetDistance 0 = none
  bool lloydOdt;
  double facetAngle = 25.0;  // degrees
};

// A mesh with, per point, the set of phases (bits) of the interface triangles it lies on.
struct Measured {
  TetMesh mesh;
  std::vector<unsigned> interfaceBits;
  long interfaceTriangles = 0;
};

struct Row {
  std::string method, setting;
  long tets = 0, phaseTets = 0;  // all; with a label other than 0
  std::size_t points = 0, interfacePoints = 0;
  long interfaceTriangles = 0;
  double correct = 0.0;
  std::size_t uncovered = 0;
  double meanMin = 0.0, p95Min = 0.0, meanMax = 0.0;
  double minDihedral = 0.0, maxDihedral = 0.0;
  double secs = 0.0;
};

using bench::mean;
using bench::quantile;

Row measure(const Measured& m, const Phantom& phantom, const LabelVolume& truth) {
  Row r;
  r.tets = static_cast<long>(m.mesh.tets.size());
  for (int l : m.mesh.labels) r.phaseTets += l != 0;
  std::vector<bool> used(m.mesh.points.size(), false);
  for (const auto& t : m.mesh.tets)
    for (int v : t) used[static_cast<std::size_t>(v)] = true;
  r.points = static_cast<std::size_t>(std::count(used.begin(), used.end(), true));
  r.interfaceTriangles = m.interfaceTriangles;

  const LabelRasterization raster = rasterizeLabelsCounted(m.mesh, truth.geometry);
  long ok = 0;
  for (std::size_t v = 0; v < truth.voxels.size(); ++v) ok += raster.labels.voxels[v] == truth.voxels[v];
  r.correct = 100.0 * static_cast<double>(ok) / static_cast<double>(truth.voxels.size());
  r.uncovered = raster.uncoveredVoxels;

  const bench::InterfaceDistances d = bench::interfaceDistances(m.mesh.points, m.interfaceBits, phantom);
  const std::vector<double>& lo = d.minRule;
  const std::vector<double>& hi = d.maxRule;
  r.interfacePoints = lo.size();
  r.meanMin = mean(lo);
  r.p95Min = quantile(lo, 0.95);
  r.meanMax = mean(hi);

  double dmin = 180.0, dmax = 0.0;
  for (const auto& t : m.mesh.tets) {
    Vec3 p[4];
    for (int i = 0; i < 4; ++i) {
      const auto& x = m.mesh.points[static_cast<std::size_t>(t[static_cast<std::size_t>(i)])];
      p[i] = Vec3(x[0], x[1], x[2]);
    }
    for (double a : tetDihedralAngles(p[0], p[1], p[2], p[3])) {
      dmin = std::min(dmin, a * 180.0 / kPi);
      dmax = std::max(dmax, a * 180.0 / kPi);
    }
  }
  r.minDihedral = dmin;
  r.maxDihedral = dmax;
  return r;
}

// DSCSeg's mesh: interface triangles are those shared by two tetrahedra of different
// labels (as in DSCSurfaceDistanceBenchmark).
Measured fromDsc(const TetMesh& mesh) {
  Measured m;
  m.mesh = mesh;
  m.interfaceBits = bench::interfaceLabelBits(mesh, &m.interfaceTriangles);
  return m;
}

// The label map as a CGAL image: one voxel of 0 around it; value = label + shift.
CGAL::Image_3 labelImage(const LabelVolume& labels, int shift) {
  const ImageGeometry& g = labels.geometry;
  const std::size_t nx = static_cast<std::size_t>(g.size[0]) + 2, ny = static_cast<std::size_t>(g.size[1]) + 2,
                    nz = static_cast<std::size_t>(g.size[2]) + 2;
  _image* im = _createImage(nx, ny, nz, 1, g.spacing[0], g.spacing[1], g.spacing[2], 1, WK_FIXED, SGN_UNSIGNED);
  auto* data = static_cast<unsigned char*>(im->data);
  std::memset(data, 0, nx * ny * nz);
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i)
        data[static_cast<std::size_t>(i + 1) + nx * (static_cast<std::size_t>(j + 1) + ny * static_cast<std::size_t>(k + 1))] =
            static_cast<unsigned char>(labels.at(i, j, k) + shift);
  // Image point (i, j, k) sits at (i vx + tx, ...): the padded voxel -1 lies one spacing
  // before the origin (the phantom's direction is the identity).
  im->tx = static_cast<float>(g.origin[0] - g.spacing[0]);
  im->ty = static_cast<float>(g.origin[1] - g.spacing[1]);
  im->tz = static_cast<float>(g.origin[2] - g.spacing[2]);
  return CGAL::Image_3(im);
}

// The 12 edges of the box [origin - s/2, origin + (n - 1/2) s].
std::vector<std::vector<K::Point_3>> boxEdges(const ImageGeometry& g) {
  std::array<std::array<double, 2>, 3> x;
  for (int a = 0; a < 3; ++a)
    x[static_cast<std::size_t>(a)] = {g.origin[a] - 0.5 * g.spacing[a],
                                      g.origin[a] + (g.size[a] - 0.5) * g.spacing[a]};
  std::vector<std::vector<K::Point_3>> edges;
  for (int axis = 0; axis < 3; ++axis)
    for (int u = 0; u < 2; ++u)
      for (int w = 0; w < 2; ++w) {
        std::array<double, 3> p0{}, p1{};
        const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
        p0[static_cast<std::size_t>(axis)] = x[static_cast<std::size_t>(axis)][0];
        p1[static_cast<std::size_t>(axis)] = x[static_cast<std::size_t>(axis)][1];
        p0[static_cast<std::size_t>(a1)] = p1[static_cast<std::size_t>(a1)] =
            x[static_cast<std::size_t>(a1)][static_cast<std::size_t>(u)];
        p0[static_cast<std::size_t>(a2)] = p1[static_cast<std::size_t>(a2)] =
            x[static_cast<std::size_t>(a2)][static_cast<std::size_t>(w)];
        edges.push_back({K::Point_3(p0[0], p0[1], p0[2]), K::Point_3(p1[0], p1[1], p1[2])});
      }
  return edges;
}

// Mesh_3 on the label map. meshBackground: labels + 1, box edges as features.
Measured runCgal(const LabelVolume& labels, const Setting& s, bool meshBackground, double& secs) {
  const int shift = meshBackground ? 1 : 0;
  const auto t0 = Clock::now();
  CGAL::get_default_random() = CGAL::Random(0);
  CGAL::Random rng(0);
  const CGAL::Image_3 image = labelImage(labels, shift);
  Domain domain = Domain::create_labeled_image_mesh_domain(image, CGAL::parameters::p_rng = &rng);
  if (meshBackground) {
    const auto edges = boxEdges(labels.geometry);
    domain.add_features(edges.begin(), edges.end());
  }
  namespace params = CGAL::parameters;
  const Criteria criteria(params::edge_size = s.facetSize, params::facet_angle = s.facetAngle,
                          params::facet_size = s.facetSize, params::facet_distance = s.facetDistance,
                          params::cell_radius_edge_ratio = 3.0, params::cell_size = s.cellSize);
  C3t3 c3t3;
  if (s.lloydOdt)
    c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, params::lloyd(params::time_limit = 120),
                                   params::odt(params::time_limit = 120), params::perturb(), params::exude());
  else
    c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria);
  secs = seconds(t0);

  Measured m;
  std::map<Tr::Vertex_handle, int> index;
  const auto indexOf = [&](Tr::Vertex_handle v) {
    const auto it = index.find(v);
    if (it != index.end()) return it->second;
    const auto& p = v->point().point();
    const int n = static_cast<int>(m.mesh.points.size());
    m.mesh.points.push_back({p.x(), p.y(), p.z()});
    index.emplace(v, n);
    return n;
  };
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
    std::array<int, 4> t{indexOf(c->vertex(0)), indexOf(c->vertex(1)), indexOf(c->vertex(2)), indexOf(c->vertex(3))};
    const auto& q = m.mesh.points;
    const Vec3 a(q[t[0]][0], q[t[0]][1], q[t[0]][2]), b(q[t[1]][0], q[t[1]][1], q[t[1]][2]),
        cc(q[t[2]][0], q[t[2]][1], q[t[2]][2]), d(q[t[3]][0], q[t[3]][1], q[t[3]][2]);
    if (orient3d(a, b, cc, d) < 0.0) std::swap(t[1], t[2]);
    m.mesh.tets.push_back(t);
    m.mesh.labels.push_back(static_cast<int>(c3t3.subdomain_index(c)) - shift);
  }
  m.interfaceBits.assign(m.mesh.points.size(), 0u);
  for (auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f) {
    const auto patch = c3t3.surface_patch_index(*f);
    int a = patch.first - shift, b = patch.second - shift;
    if (a < 0 || b < 0) continue;  // the box (background | outside)
    ++m.interfaceTriangles;
    for (int j = 1; j < 4; ++j) {
      const int v = indexOf(f->first->vertex((f->second + j) % 4));
      if (static_cast<std::size_t>(v) >= m.interfaceBits.size()) m.interfaceBits.resize(v + 1, 0u);
      m.interfaceBits[static_cast<std::size_t>(v)] |= (1u << a) | (1u << b);
    }
  }
  m.interfaceBits.resize(m.mesh.points.size(), 0u);
  return m;
}

void print(const Row& r) {
  std::printf("| %s | %s | %ld | %ld | %zu | %.2f | %zu | %ld | %zu | %.3f | %.3f | %.3f | %.1f-%.1f | %.2f |\n",
              r.method.c_str(), r.setting.c_str(), r.tets, r.phaseTets, r.points, r.correct, r.uncovered,
              r.interfaceTriangles, r.interfacePoints, r.meanMin, r.p95Min, r.meanMax, r.minDihedral, r.maxDihedral,
              r.secs);
  std::fflush(stdout);
}

// The labels mode: Mesh_3 on a label map file with the speed benchmark's criteria.
int meshLabelFile(const std::string& path) {
  const LoadedImage loaded = readImage(path);
  LabelVolume labels;
  labels.geometry = loaded.volume.geometry;
  labels.voxels.reserve(loaded.volume.voxels.size());
  for (const float x : loaded.volume.voxels) {
    if (!(x >= 0.0f && x <= 254.0f) || x != std::floor(x)) {
      std::fprintf(stderr, "DSCCgalMeshBenchmark: %s: labels must be whole numbers in 0..254\n", path.c_str());
      return 1;
    }
    labels.voxels.push_back(static_cast<unsigned char>(x));
  }
  const Setting s{"speed pipeline", 3.0, 0.0, 3.0, false, 30.0};
  double secs = 0.0;
  const Measured m = runCgal(labels, s, true, secs);
  double lo = 180.0, hi = 0.0;
  for (const auto& t : m.mesh.tets) {
    const auto p = [&](int v) {
      const auto& q = m.mesh.points[static_cast<std::size_t>(v)];
      return Vec3(q[0], q[1], q[2]);
    };
    for (const double a : tetDihedralAngles(p(t[0]), p(t[1]), p(t[2]), p(t[3]))) {
      lo = std::min(lo, a * 180.0 / kPi);
      hi = std::max(hi, a * 180.0 / kPi);
    }
  }
  std::printf("tetrahedra %zu points %zu dihedral %.1f-%.1f seconds %.2f\n", m.mesh.tets.size(),
              m.mesh.points.size(), lo, hi, secs);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  dsc::retainFreedHeapMemory();  // as the programs it is compared with
  if (argc == 3 && std::string(argv[1]) == "labels") {
    try {
      return meshLabelFile(argv[2]);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "DSCCgalMeshBenchmark: %s\n", e.what());
      return 1;
    }
  }
  const int size = argc > 1 ? std::atoi(argv[1]) : 100;
  const int levels = argc > 2 ? std::atoi(argv[2]) : 5;
  if (size < 16 || size > 512 || levels < 1 || levels > 5) {
    std::fprintf(stderr, "usage: DSCCgalMeshBenchmark [size 16..512] [levels 1..5]\n");
    return 2;
  }
  PhantomParameters pp;
  pp.size = {size, size, size};
  pp.phases = 3;
  pp.seed = 1;
  const PhantomVolumes clean = generatePhantom(pp);  // noise-free: the ground-truth intensities
  pp.noiseVariance = 0.01;
  const PhantomVolumes noisy = generatePhantom(pp);
  const Phantom phantom = makeDefaultPhantom(pp);
  const LabelVolume& truth = clean.labels;

  std::printf("phantom %d^3, 3 phases, seed 1; CGAL %s, Mesh_3 facet_angle 25, cell_radius_edge_ratio 3\n\n", size,
              CGAL_VERSION_STR);
  std::printf("| method | setting | tets | tets of phases 1-2 | points | correct voxels %% | uncovered voxels | "
              "interface triangles | interface points | mean distance (mm) | 95th percentile (mm) | "
              "mean, max rule (mm) | dihedral min-max | time s |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|\n");

  std::vector<std::string> notes;
  // DSCSeg at edge 3 (the comparison's size) and at its defaults (the edge from the image: 2 on
  // these sharp phantoms of low noise).
  for (const double edge : {3.0, 0.0})
  for (const auto& [name, image] :
       {std::pair<const char*, const FloatVolume*>{"DSCSeg, variance 0.01", &noisy.image},
        std::pair<const char*, const FloatVolume*>{"DSCSeg, noise-free image", &clean.image}}) {
    const auto t0 = Clock::now();
    SegmentationParameters sp;
    sp.edgeLength = edge;  // 1 mm voxels
    const SegmentationResult r = segmentIntensity(*image, sp);
    const double secs = seconds(t0);
    Row row = measure(fromDsc(physicalTetMesh(r.complex, image->geometry)), phantom, truth);
    row.method = name;
    const std::string used = "edge " + std::to_string(static_cast<int>(r.stats.edgeLength)) + " mm, " +
                             (r.stats.nearestSampling ? "nearest" : "trilinear");
    row.setting = edge > 0.0 ? used : "defaults (" + used + ")";
    row.secs = secs;
    print(row);
    long ok = 0;
    for (std::size_t v = 0; v < truth.voxels.size(); ++v) ok += r.voxels.labels[v] == truth.voxels[v];
    char line[200];
    std::snprintf(line, sizeof line, "%s, %s: correct voxels by its own ray-cast label map %.2f %%", name,
                  row.setting.c_str(),
                  100.0 * static_cast<double>(ok) / static_cast<double>(truth.voxels.size()));
    notes.push_back(line);
  }

  const Setting settings[] = {
      {"size 8, distance 1, cell 10", 8.0, 1.0, 10.0, false},
      {"size 5, distance 0.5, cell 8", 5.0, 0.5, 8.0, false},
      {"size 4, distance 0.4, cell 7", 4.0, 0.4, 7.0, false},
      {"size 3, distance 0.3, cell 6", 3.0, 0.3, 6.0, false},
      {"size 2, distance 0.2, cell 4", 2.0, 0.2, 4.0, false},
  };
  std::vector<Setting> runs(settings, settings + levels);
  // Without a cell-size bound the inside is graded by the radius-edge bound alone, as
  // DSCSeg's coarsening grades it.
  runs.push_back({"size 5, distance 0.5, no cell size", 5.0, 0.5, 0.0, false});
  runs.push_back({"size 4, distance 0.4, no cell size", 4.0, 0.4, 0.0, false});
  runs.push_back({"size 5, distance 0.5, cell 8, + Lloyd + ODT", 5.0, 0.5, 8.0, true});
  for (bool meshBackground : {false, true})
    for (const Setting& s : runs) {
      double secs = 0.0;
      const Measured m = runCgal(truth, s, meshBackground, secs);
      Row row = measure(m, phantom, truth);
      row.method = meshBackground ? "Mesh_3 on truth, all phases" : "Mesh_3 on truth, phases 1-2";
      row.setting = s.name;
      row.secs = secs;
      print(row);
    }
  std::printf("\n");
  for (const std::string& s : notes) std::printf("%s\n", s.c_str());
  return 0;
}
