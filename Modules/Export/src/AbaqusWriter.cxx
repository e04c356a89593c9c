// Abaqus / CalculiX .inp. CalculiX rejects numeric fields over 20 characters, hence
// Bounded coordinates (at most 16 significant digits, fewer if the exponent needs the
// room); every data line holds at most 8 numbers, as Abaqus requires of *ELEMENT lines.
#include <cctype>

#include "NumberText.h"
#include "dsc/StagedFile.h"
#include "Writers.h"

namespace dsc::detail {
namespace {

constexpr int kFieldWidth = 20;

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

void writeAbaqus(const TetMesh& mesh, const Phases& phases, const std::string& path) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "** DSCSeg labelled tetrahedral mesh: " << mesh.points.size() << " nodes, " << mesh.tets.size()
        << " C3D4 elements, " << phases.size() << " phases; coordinates in mm (LPS)\n";
    out << "*HEADING\nDSCSeg labelled tetrahedral mesh\n*NODE\n";
    for (std::size_t v = 0; v < mesh.points.size(); ++v) {
      const auto& p = mesh.points[v];
      out << v + 1 << ", " << Bounded{p[0], kFieldWidth} << ", " << Bounded{p[1], kFieldWidth} << ", "
          << Bounded{p[2], kFieldWidth} << '\n';
    }
    std::size_t tag = 1;
    for (const ExportPhase& p : phases) {
      out << "*ELEMENT, TYPE=C3D4, ELSET=" << upper(p.name) << '\n';
      for (int t : p.tets) {
        const auto& v = mesh.tets[static_cast<std::size_t>(t)];
        out << tag++ << ", " << v[0] + 1 << ", " << v[1] + 1 << ", " << v[2] + 1 << ", " << v[3] + 1 << '\n';
      }
    }
    // Materials are the analyst's choice; a commented template per element set shows
    // what CalculiX needs (every set with a material named in a *SOLID SECTION).
    for (const ExportPhase& p : phases) {
      const std::string set = upper(p.name);
      out << "** Material placeholder for ELSET=" << set << " (label " << p.label << "), uncomment and edit:\n"
          << "** *MATERIAL, NAME=" << set << "_MAT\n"
          << "** *ELASTIC\n"
          << "** 1000., 0.3\n"
          << "** *SOLID SECTION, ELSET=" << set << ", MATERIAL=" << set << "_MAT\n";
    }
  });
}

}  // namespace dsc::detail
