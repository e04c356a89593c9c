// Per-phase boundary surfaces (extractPhaseSurface) as .vtp (all phases, cell array
// "phase"), .stl (one file per phase) and .obj (one group per phase).
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>

#include "NumberText.h"
#include "dsc/StagedFile.h"
#include "Writers.h"
#include "dsc/Error.h"
#include "dsc/export/PhaseSurface.h"

namespace dsc::detail {
namespace {

std::array<double, 3> unitNormal(const TriangleSurface& s, const std::array<int, 3>& tri) {
  const auto& a = s.points[static_cast<std::size_t>(tri[0])];
  const auto& b = s.points[static_cast<std::size_t>(tri[1])];
  const auto& c = s.points[static_cast<std::size_t>(tri[2])];
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  std::array<double, 3> n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (len > 0) {
    for (double& x : n) x /= len;
  }
  return n;
}

void putFloat(std::ostream& out, double value) {
  const float f = static_cast<float>(value);
  char bytes[4];
  std::memcpy(bytes, &f, 4);  // STL is little-endian, as are the hosts we build for
  out.write(bytes, 4);
}

void writeStl(std::ostream& out, const TriangleSurface& s, const std::string& name, bool binary) {
  if (binary) {
    char header[80] = {};
    const std::string text = "DSCSeg phase surface " + name + ", LPS mm";
    std::memcpy(header, text.data(), std::min<std::size_t>(text.size(), sizeof header));
    out.write(header, sizeof header);
    const auto count = static_cast<std::uint32_t>(s.triangles.size());
    char countBytes[4];
    std::memcpy(countBytes, &count, 4);
    out.write(countBytes, 4);
    for (const auto& tri : s.triangles) {
      for (double x : unitNormal(s, tri)) putFloat(out, x);
      for (int v : tri) {
        for (double x : s.points[static_cast<std::size_t>(v)]) putFloat(out, x);
      }
      out.write("\0\0", 2);  // attribute byte count
    }
    return;
  }
  out << "solid " << name << '\n';
  for (const auto& tri : s.triangles) {
    const auto n = unitNormal(s, tri);
    out << "  facet normal " << Shortest{n[0]} << ' ' << Shortest{n[1]} << ' ' << Shortest{n[2]} << "\n    outer loop\n";
    for (int v : tri) {
      const auto& p = s.points[static_cast<std::size_t>(v)];
      out << "      vertex " << Shortest{p[0]} << ' ' << Shortest{p[1]} << ' ' << Shortest{p[2]} << '\n';
    }
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid " << name << '\n';
}

}  // namespace

void writeSurfacesVtp(const TetMesh& mesh, const Phases& phases, const std::string& path, bool includeBoxFaces) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> triangles;
  vtkNew<vtkIntArray> phaseArray;
  phaseArray->SetName("phase");
  for (const ExportPhase& p : phases) {
    const TriangleSurface s = extractPhaseSurface(mesh, p.label, includeBoxFaces);
    const vtkIdType base = points->GetNumberOfPoints();
    for (const auto& x : s.points) points->InsertNextPoint(x.data());
    for (const auto& tri : s.triangles) {
      const vtkIdType ids[3] = {base + tri[0], base + tri[1], base + tri[2]};
      triangles->InsertNextCell(3, ids);
      phaseArray->InsertNextValue(p.label);
    }
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetPolys(triangles);
  poly->GetCellData()->SetScalars(phaseArray);
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(poly);
  writer->SetWriteToOutputString(true);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToZLib();
  if (writer->Write() != 1) throw OutputError(path + ": VTK could not serialise the surfaces");
  const std::string text = writer->GetOutputString();
  writeFileAtomically(path, [&](std::ostream& out) { out.write(text.data(), static_cast<std::streamsize>(text.size())); });
}

void writeSurfacesStl(const TetMesh& mesh, const Phases& phases, const std::string& path, bool includeBoxFaces,
                      bool binary) {
  const std::filesystem::path p(path);
  std::vector<TriangleSurface> surfaces;
  surfaces.reserve(phases.size());
  std::vector<std::pair<std::string, std::function<void(std::ostream&)>>> files;
  for (const ExportPhase& phase : phases) surfaces.push_back(extractPhaseSurface(mesh, phase.label, includeBoxFaces));
  for (std::size_t i = 0; i < phases.size(); ++i) {
    const std::string file = (p.parent_path() / (p.stem().string() + "_" + phases[i].name + ".stl")).string();
    files.emplace_back(file, [&, i](std::ostream& out) { writeStl(out, surfaces[i], phases[i].name, binary); });
  }
  writeFilesAtomically(files);
}

void writeSurfacesObj(const TetMesh& mesh, const Phases& phases, const std::string& path, bool includeBoxFaces) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "# DSCSeg phase boundary surfaces, LPS mm, one group per phase\n";
    std::size_t base = 1;  // OBJ indices are 1-based and global to the file
    for (const ExportPhase& phase : phases) {
      const TriangleSurface s = extractPhaseSurface(mesh, phase.label, includeBoxFaces);
      out << "o " << phase.name << "\ng " << phase.name << '\n';
      for (const auto& x : s.points) out << "v " << Shortest{x[0]} << ' ' << Shortest{x[1]} << ' ' << Shortest{x[2]} << '\n';
      for (const auto& tri : s.triangles) {
        out << "f " << base + static_cast<std::size_t>(tri[0]) << ' ' << base + static_cast<std::size_t>(tri[1]) << ' '
            << base + static_cast<std::size_t>(tri[2]) << '\n';
      }
      base += s.points.size();
    }
  });
}

}  // namespace dsc::detail
