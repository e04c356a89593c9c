// FEBio 4.0 .feb. FEBio refuses a model whose solid domains have no material, so each
// phase gets a neo-Hookean placeholder (E = 1, v = 0.3) the analyst replaces; names are
// identifiers and need no XML escaping.
#include "NumberText.h"
#include "dsc/StagedFile.h"
#include "Writers.h"

namespace dsc::detail {

void writeFebio(const TetMesh& mesh, const Phases& phases, const std::string& path) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n"
        << "<!-- DSCSeg labelled tetrahedral mesh, coordinates in mm (LPS). Materials are placeholders. -->\n"
        << "<febio_spec version=\"4.0\">\n"
        << "  <Module type=\"solid\"/>\n"
        << "  <Material>\n";
    int id = 1;
    for (const ExportPhase& p : phases) {
      out << "    <material id=\"" << id++ << "\" name=\"" << p.name << "\" type=\"neo-Hookean\">\n"
          << "      <density>1</density>\n      <E>1</E>\n      <v>0.3</v>\n    </material>\n";
    }
    out << "  </Material>\n  <Mesh>\n    <Nodes name=\"all\">\n";
    for (std::size_t v = 0; v < mesh.points.size(); ++v) {
      const auto& p = mesh.points[v];
      out << "      <node id=\"" << v + 1 << "\">" << Shortest{p[0]} << ',' << Shortest{p[1]} << ','
          << Shortest{p[2]} << "</node>\n";
    }
    out << "    </Nodes>\n";
    std::size_t tag = 1;
    for (const ExportPhase& p : phases) {
      out << "    <Elements type=\"tet4\" name=\"" << p.name << "\">\n";
      for (int t : p.tets) {
        const auto& v = mesh.tets[static_cast<std::size_t>(t)];
        out << "      <elem id=\"" << tag++ << "\">" << v[0] + 1 << ',' << v[1] + 1 << ',' << v[2] + 1 << ','
            << v[3] + 1 << "</elem>\n";
      }
      out << "    </Elements>\n";
    }
    out << "  </Mesh>\n  <MeshDomains>\n";
    for (const ExportPhase& p : phases) {
      out << "    <SolidDomain name=\"" << p.name << "\" mat=\"" << p.name << "\"/>\n";
    }
    out << "  </MeshDomains>\n</febio_spec>\n";
  });
}

}  // namespace dsc::detail
