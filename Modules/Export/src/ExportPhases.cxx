#include "ExportPhases.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include "dsc/Error.h"
#include "dsc/Parallel.h"
#include "dsc/export/PhasePalette.h"
#include "dsc/mesh/Geometry.h"

namespace dsc::detail {

namespace {

// The engine's orientation predicate: det[p1-p0, p2-p0, p3-p0].
double orientation(const std::array<double, 3>& p0, const std::array<double, 3>& p1,
                   const std::array<double, 3>& p2, const std::array<double, 3>& p3) {
  const auto vec = [](const std::array<double, 3>& p) { return Vec3(p[0], p[1], p[2]); };
  return orient3d(vec(p0), vec(p1), vec(p2), vec(p3));
}

// The first i of [0, n) for which `bad` holds, or n; chunks on all threads, the first
// chunk that has one decides, so the answer is the serial loop's.
template <class Bad>
std::size_t firstBad(std::size_t n, Bad&& bad) {
  constexpr std::size_t kGrain = 1 << 15;
  std::vector<std::size_t> first(chunkCount(n, kGrain), n);
  parallelChunks(n, kGrain, [&](std::size_t chunk, std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
      if (bad(i)) {
        first[chunk] = i;
        return;
      }
  });
  for (std::size_t f : first)
    if (f < n) return f;
  return n;
}

}  // namespace

void requireExportableMesh(const TetMesh& mesh, const std::string& context) {
  const auto fail = [&](const std::string& what) { throw ParameterError(context + ": " + what); };
  if (mesh.tets.empty()) fail("the mesh has no tetrahedra");
  if (mesh.labels.size() != mesh.tets.size()) {
    fail("the mesh has " + std::to_string(mesh.labels.size()) + " labels for " + std::to_string(mesh.tets.size()) +
         " tetrahedra");
  }
  const std::size_t badPoint = firstBad(mesh.points.size(), [&](std::size_t i) {
    const auto& x = mesh.points[i];
    return !(std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]));
  });
  if (badPoint < mesh.points.size()) fail("point " + std::to_string(badPoint) + " has a non-finite coordinate");
  const int n = static_cast<int>(mesh.points.size());
  // What is wrong with tetrahedron t, checked in this order; nullptr when nothing is.
  const auto problem = [&](std::size_t t) -> const char* {
    const auto& v = mesh.tets[t];
    for (int k = 0; k < 4; ++k) {
      if (v[k] < 0 || v[k] >= n) return " refers to a point out of range";
      for (int m = 0; m < k; ++m)
        if (v[k] == v[m]) return " repeats a vertex";
    }
    if (mesh.labels[t] < 0) return " has a negative label";
    if (!(orientation(mesh.points[v[0]], mesh.points[v[1]], mesh.points[v[2]], mesh.points[v[3]]) > 0.0))
      return " is not positively oriented";
    return nullptr;
  };
  const std::size_t badTet = firstBad(mesh.tets.size(), [&](std::size_t t) { return problem(t) != nullptr; });
  if (badTet < mesh.tets.size()) fail("tetrahedron " + std::to_string(badTet) + problem(badTet));
}

std::string phaseIdentifier(const std::string& name) {
  std::string id;
  id.reserve(name.size());
  for (char c : name) id += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (id.empty() || !std::isalpha(static_cast<unsigned char>(id[0]))) id = "phase_" + id;
  return id;
}

std::vector<ExportPhase> collectPhases(const TetMesh& mesh) {
  std::map<int, std::vector<int>> byLabel;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) byLabel[mesh.labels[t]].push_back(static_cast<int>(t));
  std::vector<ExportPhase> phases;
  phases.reserve(byLabel.size());
  // Names are compared case-insensitively (Abaqus and CalculiX upper-case them); a clash
  // is resolved by appending the label, which is unique.
  std::set<std::string> taken;
  const auto upper = [](std::string s) {
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
  };
  for (auto& [label, tets] : byLabel) {
    const PhaseInfo info = phaseOf(mesh, label);
    ExportPhase p;
    p.label = label;
    p.name = phaseIdentifier(info.name);
    if (taken.count(upper(p.name))) p.name += "_" + std::to_string(label);
    while (taken.count(upper(p.name))) p.name += "_";
    taken.insert(upper(p.name));
    p.rgba = info.rgba;
    p.tets = std::move(tets);
    phases.push_back(std::move(p));
  }
  return phases;
}

}  // namespace dsc::detail
