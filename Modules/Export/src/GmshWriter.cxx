// Gmsh MSH 4.1 and 2.2, ASCII. Gmsh tags must be positive, so phase `label` is physical
// group and volume entity label + 1, named after the phase; node and element tags are
// index + 1. Elements are written phase by phase, in increasing label order.
#include <algorithm>
#include <limits>

#include "NumberText.h"
#include "dsc/StagedFile.h"
#include "Writers.h"
#include "dsc/Error.h"

namespace dsc::detail {
namespace {

void writePhysicalNames(std::ostream& out, const Phases& phases) {
  out << "$PhysicalNames\n" << phases.size() << '\n';
  for (const ExportPhase& p : phases) out << "3 " << p.label + 1 << " \"" << p.name << "\"\n";
  out << "$EndPhysicalNames\n";
}

void writeMsh41(std::ostream& out, const TetMesh& mesh, const Phases& phases) {
  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  writePhysicalNames(out, phases);

  // Each node is listed in the block of the first volume that uses it (Gmsh needs every
  // node in exactly one entity; interface nodes would belong to surfaces we do not
  // create). Nodes no tetrahedron uses go with the first volume.
  const std::size_t n = mesh.points.size();
  std::vector<std::size_t> owner(n, std::numeric_limits<std::size_t>::max());
  for (std::size_t e = 0; e < phases.size(); ++e) {
    for (int t : phases[e].tets) {
      for (int v : mesh.tets[static_cast<std::size_t>(t)]) {
        owner[static_cast<std::size_t>(v)] = std::min(owner[static_cast<std::size_t>(v)], e);
      }
    }
  }
  std::vector<std::vector<std::size_t>> nodesOf(phases.size());
  for (std::size_t v = 0; v < n; ++v) nodesOf[owner[v] < phases.size() ? owner[v] : 0].push_back(v);

  out << "$Entities\n0 0 0 " << phases.size() << '\n';
  for (const ExportPhase& p : phases) {
    std::array<double, 3> lo{}, hi{};
    lo.fill(std::numeric_limits<double>::infinity());
    hi.fill(-std::numeric_limits<double>::infinity());
    for (int t : p.tets) {
      for (int v : mesh.tets[static_cast<std::size_t>(t)]) {
        for (int a = 0; a < 3; ++a) {
          lo[a] = std::min(lo[a], mesh.points[static_cast<std::size_t>(v)][a]);
          hi[a] = std::max(hi[a], mesh.points[static_cast<std::size_t>(v)][a]);
        }
      }
    }
    out << p.label + 1 << ' ' << Shortest{lo[0]} << ' ' << Shortest{lo[1]} << ' ' << Shortest{lo[2]} << ' '
        << Shortest{hi[0]} << ' ' << Shortest{hi[1]} << ' ' << Shortest{hi[2]} << " 1 " << p.label + 1 << " 0\n";
  }
  out << "$EndEntities\n";

  out << "$Nodes\n" << phases.size() << ' ' << n << " 1 " << n << '\n';
  for (std::size_t e = 0; e < phases.size(); ++e) {
    out << "3 " << phases[e].label + 1 << " 0 " << nodesOf[e].size() << '\n';
    for (std::size_t v : nodesOf[e]) out << v + 1 << '\n';
    for (std::size_t v : nodesOf[e]) {
      const auto& p = mesh.points[v];
      out << Shortest{p[0]} << ' ' << Shortest{p[1]} << ' ' << Shortest{p[2]} << '\n';
    }
  }
  out << "$EndNodes\n";

  const std::size_t tetCount = mesh.tets.size();
  out << "$Elements\n" << phases.size() << ' ' << tetCount << " 1 " << tetCount << '\n';
  std::size_t tag = 1;
  for (const ExportPhase& p : phases) {
    out << "3 " << p.label + 1 << " 4 " << p.tets.size() << '\n';
    for (int t : p.tets) {
      const auto& v = mesh.tets[static_cast<std::size_t>(t)];
      out << tag++ << ' ' << v[0] + 1 << ' ' << v[1] + 1 << ' ' << v[2] + 1 << ' ' << v[3] + 1 << '\n';
    }
  }
  out << "$EndElements\n";
}

void writeMsh22(std::ostream& out, const TetMesh& mesh, const Phases& phases) {
  out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
  writePhysicalNames(out, phases);
  out << "$Nodes\n" << mesh.points.size() << '\n';
  for (std::size_t v = 0; v < mesh.points.size(); ++v) {
    const auto& p = mesh.points[v];
    out << v + 1 << ' ' << Shortest{p[0]} << ' ' << Shortest{p[1]} << ' ' << Shortest{p[2]} << '\n';
  }
  out << "$EndNodes\n$Elements\n" << mesh.tets.size() << '\n';
  std::size_t tag = 1;
  for (const ExportPhase& p : phases) {
    for (int t : p.tets) {
      const auto& v = mesh.tets[static_cast<std::size_t>(t)];
      // type 4 (tetrahedron), 2 tags: physical group, elementary entity
      out << tag++ << " 4 2 " << p.label + 1 << ' ' << p.label + 1 << ' ' << v[0] + 1 << ' ' << v[1] + 1 << ' '
          << v[2] + 1 << ' ' << v[3] + 1 << '\n';
    }
  }
  out << "$EndElements\n";
}

}  // namespace

void writeGmsh(const TetMesh& mesh, const Phases& phases, const std::string& path, int version) {
  if (version != 41 && version != 22) {
    throw ParameterError(path + ": unsupported Gmsh version " + std::to_string(version) + " (use 41 or 22)");
  }
  writeFileAtomically(path, [&](std::ostream& out) {
    if (version == 41) {
      writeMsh41(out, mesh, phases);
    } else {
      writeMsh22(out, mesh, phases);
    }
  });
}

}  // namespace dsc::detail
