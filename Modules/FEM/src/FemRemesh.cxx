// The only translation unit that talks to TetGen (AGPL-3.0).
#include "dsc/fem/FemRemesh.h"

#include <tetgen.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numeric>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "dsc/Error.h"
#include "dsc/mesh/FaceMatching.h"
#include "dsc/mesh/Geometry.h"

namespace dsc {

namespace {

using Point = std::array<double, 3>;

// Six times the signed volume: the engine's predicate (Geometry.h).
double signedVolume6(const Point& a, const Point& b, const Point& c, const Point& d) {
  return orient3d(Vec3(a[0], a[1], a[2]), Vec3(b[0], b[1], b[2]), Vec3(c[0], c[1], c[2]), Vec3(d[0], d[1], d[2]));
}

// The sorted vertices of face i (opposite corner i) of tetrahedron t.
std::array<int, 3> sortedFace(const std::array<int, 4>& t, int i) {
  std::array<int, 3> f{};
  for (std::size_t k = 0; k < 3; ++k) f[k] = t[static_cast<std::size_t>(kFaceVertex[i][k])];
  std::sort(f.begin(), f.end());
  return f;
}

struct DisjointSets {
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      x = parent[static_cast<std::size_t>(x)];
    }
    return x;
  }
  void unite(int a, int b) { parent[static_cast<std::size_t>(find(a))] = find(b); }
  std::vector<int> parent;
};

std::string tetgenFailure(int code) {
  switch (code) {
    case 1: return "out of memory";
    case 2: return "internal error";
    case 3: return "the interfaces intersect themselves";
    case 4: return "an input feature is smaller than TetGen's tolerance";
    case 5: return "two input facets are too close";
    case 10: return "invalid input";
    default: return "error";
  }
}

void checkInput(const TetMesh& mesh) {
  if (mesh.labels.size() != mesh.tets.size())
    throw ParameterError("remeshForFem: " + std::to_string(mesh.labels.size()) + " labels for " +
                         std::to_string(mesh.tets.size()) + " tetrahedra");
  if (mesh.tets.empty()) throw ParameterError("remeshForFem: the mesh has no tetrahedra");
  const int n = static_cast<int>(mesh.points.size());
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    for (const int v : mesh.tets[t])
      if (v < 0 || v >= n)
        throw ParameterError("remeshForFem: tetrahedron " + std::to_string(t) + " has a vertex index out of range");
    if (mesh.labels[t] < 0) throw ParameterError("remeshForFem: negative label at tetrahedron " + std::to_string(t));
    const auto& q = mesh.tets[t];
    if (!(signedVolume6(mesh.points[static_cast<std::size_t>(q[0])], mesh.points[static_cast<std::size_t>(q[1])],
                        mesh.points[static_cast<std::size_t>(q[2])], mesh.points[static_cast<std::size_t>(q[3])]) > 0.0))
      throw ParameterError("remeshForFem: tetrahedron " + std::to_string(t) + " is not positively oriented");
  }
}

}  // namespace

std::string femRemeshSwitches(const FemRemeshParameters& p) {
  for (const auto& [range, value] : {std::pair{ranges::femRadiusEdge, p.maxRadiusEdgeRatio},
                                      std::pair{ranges::femMinDihedralDegrees, p.minDihedralDegrees},
                                      std::pair{ranges::femMaxDihedralDegrees, p.maxDihedralDegrees}})
    if (!inRange(range, value))
      throw ParameterError(std::string("remeshForFem: the ") + range.name + " must be in " + rangeText(range));
  if (!(p.maxVolume >= 0.0 && std::isfinite(p.maxVolume)))
    throw ParameterError("remeshForFem: the maximum volume must be >= 0 (0 = none)");
  std::ostringstream s;
  s << std::setprecision(10);
  // p: PLC; q: quality; A: region attributes; Y: no Steiner points on the facets (the
  // interfaces stay exactly as segmented); z: numbering from 0; Q: quiet; o/: the
  // dihedral angle above which the optimisation acts.
  s << "pq" << p.maxRadiusEdgeRatio << '/' << p.minDihedralDegrees << "o/" << p.maxDihedralDegrees;
  if (p.maxVolume > 0.0) s << 'a' << p.maxVolume;
  if (p.maxSteinerPoints > 0) s << 'S' << p.maxSteinerPoints;
  s << "AYzQ";
  return s.str();
}

TetMesh remeshForFem(const TetMesh& input, const FemRemeshParameters& given, FemRemeshReport* report) {
  FemRemeshParameters parameters = given;
  if (parameters.maxSteinerPoints < 0) throw ParameterError("remeshForFem: the Steiner point bound must be >= 0");
  if (parameters.maxSteinerPoints == 0)
    parameters.maxSteinerPoints = std::max<long>(100000, 20 * static_cast<long>(input.points.size()));
  const std::string switches = femRemeshSwitches(parameters);
  if (report) report->switches = switches;
  checkInput(input);
  TetMesh graded;
  if (parameters.gradeBoundary) {
    graded = input;
    const BoundaryGradingStats g = gradeBoundaryToInterfaces(graded, parameters.boundaryGrading);
    if (report) report->boundarySplits = g.splits;
  }
  const TetMesh& mesh = parameters.gradeBoundary ? graded : input;

  // Facets (interfaces and boundary, in the order of their sorted vertices) and the
  // face-connected same-label components, from the engine's face table.
  std::vector<std::array<Index, 4>> across;
  if (!matchFaces(mesh.tets, mesh.points.size(), nullptr, across))
    throw ParameterError("remeshForFem: a face is shared by more than two tetrahedra");
  std::vector<std::array<int, 3>> facets;
  DisjointSets components(mesh.tets.size());
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (int i = 0; i < 4; ++i) {
      const Index n = across[t][static_cast<std::size_t>(i)];
      if (n == kNoIndex) {
        facets.push_back(sortedFace(mesh.tets[t], i));
      } else if (static_cast<std::size_t>(n) > t) {  // each shared face once
        if (mesh.labels[t] != mesh.labels[static_cast<std::size_t>(n)]) facets.push_back(sortedFace(mesh.tets[t], i));
        else components.unite(static_cast<int>(t), static_cast<int>(n));
      }
    }
  std::sort(facets.begin(), facets.end());
  across = {};

  if (report) report->facets = static_cast<long>(facets.size());

  // The PLC's points: the facets' vertices, numbered densely.
  std::vector<int> plcIndex(mesh.points.size(), -1);
  std::vector<int> plcPoints;
  for (const auto& f : facets)
    for (const int v : f)
      if (plcIndex[static_cast<std::size_t>(v)] < 0) {
        plcIndex[static_cast<std::size_t>(v)] = static_cast<int>(plcPoints.size());
        plcPoints.push_back(v);
      }

  // One region per component: the barycentre of its first tetrahedron, attribute = label.
  std::vector<int> seeds;
  {
    std::vector<char> seen(mesh.tets.size(), 0);
    for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
      const int r = components.find(static_cast<int>(t));
      if (!seen[static_cast<std::size_t>(r)]) {
        seen[static_cast<std::size_t>(r)] = 1;
        seeds.push_back(static_cast<int>(t));
      }
    }
  }

  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(plcPoints.size());
  in.pointlist = new REAL[plcPoints.size() * 3];
  for (std::size_t i = 0; i < plcPoints.size(); ++i)
    for (std::size_t d = 0; d < 3; ++d) in.pointlist[3 * i + d] = mesh.points[static_cast<std::size_t>(plcPoints[i])][d];
  in.numberoffacets = static_cast<int>(facets.size());
  in.facetlist = new tetgenio::facet[facets.size()];
  in.facetmarkerlist = new int[facets.size()];
  for (std::size_t i = 0; i < facets.size(); ++i) {
    tetgenio::facet& f = in.facetlist[i];
    tetgenio::init(&f);
    f.numberofpolygons = 1;
    f.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&f.polygonlist[0]);
    f.polygonlist[0].numberofvertices = 3;
    f.polygonlist[0].vertexlist = new int[3];
    for (std::size_t k = 0; k < 3; ++k)
      f.polygonlist[0].vertexlist[k] = plcIndex[static_cast<std::size_t>(facets[i][k])];
    in.facetmarkerlist[i] = 1;
  }
  in.numberofregions = static_cast<int>(seeds.size());
  in.regionlist = new REAL[seeds.size() * 5];
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const auto& t = mesh.tets[static_cast<std::size_t>(seeds[i])];
    for (std::size_t d = 0; d < 3; ++d) {
      double c = 0.0;
      for (const int v : t) c += mesh.points[static_cast<std::size_t>(v)][d];
      in.regionlist[5 * i + d] = c / 4.0;
    }
    in.regionlist[5 * i + 3] = mesh.labels[static_cast<std::size_t>(seeds[i])];
    in.regionlist[5 * i + 4] = 0.0;  // no per-region volume bound
  }

  std::vector<char> sw(switches.begin(), switches.end());
  sw.push_back('\0');
  try {
    tetrahedralize(sw.data(), &in, &out);
  } catch (const int code) {
    throw FemRemeshError("TetGen failed (exit code " + std::to_string(code) + ": " + tetgenFailure(code) +
                         ") on " + std::to_string(facets.size()) + " interface/boundary triangles");
  }

  if (out.numberoftetrahedra <= 0 || out.numberofcorners < 4 || out.numberoftetrahedronattributes < 1)
    throw FemRemeshError("TetGen returned no labelled tetrahedra");
  int maxLabel = 0;
  for (const int l : mesh.labels) maxLabel = std::max(maxLabel, l);

  TetMesh result;
  result.phases = mesh.phases;
  result.points.resize(static_cast<std::size_t>(out.numberofpoints));
  for (std::size_t i = 0; i < result.points.size(); ++i)
    for (std::size_t d = 0; d < 3; ++d) result.points[i][d] = out.pointlist[3 * i + d];
  const std::size_t corners = static_cast<std::size_t>(out.numberofcorners);
  const std::size_t attrs = static_cast<std::size_t>(out.numberoftetrahedronattributes);
  result.tets.resize(static_cast<std::size_t>(out.numberoftetrahedra));
  result.labels.resize(result.tets.size());
  for (std::size_t t = 0; t < result.tets.size(); ++t) {
    std::array<int, 4> q{};
    for (std::size_t k = 0; k < 4; ++k) {
      q[k] = out.tetrahedronlist[corners * t + k];
      if (q[k] < 0 || q[k] >= out.numberofpoints) throw FemRemeshError("TetGen returned a vertex index out of range");
    }
    const double vol = signedVolume6(result.points[static_cast<std::size_t>(q[0])], result.points[static_cast<std::size_t>(q[1])],
                                     result.points[static_cast<std::size_t>(q[2])], result.points[static_cast<std::size_t>(q[3])]);
    if (vol == 0.0) throw FemRemeshError("TetGen returned a degenerate tetrahedron");
    if (vol < 0.0) std::swap(q[2], q[3]);  // TetGen's orientation is the opposite of ours
    result.tets[t] = q;
    const double a = out.tetrahedronattributelist[attrs * t];
    const int label = static_cast<int>(std::lround(a));
    if (label < 0 || label > maxLabel || std::abs(a - label) > 1e-9)
      throw FemRemeshError("TetGen returned a tetrahedron outside every seeded region (attribute " +
                           std::to_string(a) + ")");
    result.labels[t] = label;
  }
  if (parameters.removeSlivers) {
    SliverRemovalParameters sp = parameters.sliverRemoval;
    sp.minDihedralDegrees = parameters.minDihedralDegrees;
    const SliverRemovalStats s = removeSlivers(result, sp);
    if (report) report->slivers = s;
  }
  return result;
}

}  // namespace dsc
