// .vtu (3D Slicer) and legacy .vtk. VTK serialises into a string and our own staged
// stream writes it, so the atomic-write and full-disk handling is the same as for every
// other format (and VTK's writers never touch the destination themselves).
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cmath>

#include "dsc/StagedFile.h"
#include "Writers.h"
#include "dsc/Error.h"
#include "dsc/export/PhasePalette.h"

namespace dsc::detail {
namespace {

vtkNew<vtkUnstructuredGrid> makeGrid(const TetMesh& mesh) {
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();  // LPS mm, full precision
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.points.size()));
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    points->SetPoint(static_cast<vtkIdType>(i), mesh.points[i].data());
  }
  grid->SetPoints(points);
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(static_cast<vtkIdType>(mesh.tets.size()), static_cast<vtkIdType>(4 * mesh.tets.size()));
  for (const auto& t : mesh.tets) {
    const vtkIdType ids[4] = {t[0], t[1], t[2], t[3]};
    cells->InsertNextCell(4, ids);
  }
  grid->SetCells(VTK_TETRA, cells);
  vtkNew<vtkIntArray> labels;
  labels->SetName("labels");
  labels->SetNumberOfValues(static_cast<vtkIdType>(mesh.labels.size()));
  for (std::size_t i = 0; i < mesh.labels.size(); ++i) labels->SetValue(static_cast<vtkIdType>(i), mesh.labels[i]);
  grid->GetCellData()->SetScalars(labels);  // active scalars: Slicer colours by them
  return grid;
}

unsigned char toByte(double c) {
  const double clamped = c < 0.0 ? 0.0 : (c > 1.0 ? 1.0 : c);
  return static_cast<unsigned char>(std::lround(clamped * 255.0));
}

}  // namespace

void writeVtu(const TetMesh& mesh, const Phases& phases, const std::string& path, const MeshExportOptions& options) {
  vtkNew<vtkUnstructuredGrid> grid = makeGrid(mesh);
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("colors");
  colors->SetNumberOfComponents(4);
  colors->SetNumberOfTuples(static_cast<vtkIdType>(mesh.tets.size()));
  for (const ExportPhase& p : phases) {
    const unsigned char rgba[4] = {toByte(p.rgba[0]), toByte(p.rgba[1]), toByte(p.rgba[2]), toByte(p.rgba[3])};
    for (int t : p.tets) {
      for (int c = 0; c < 4; ++c) colors->SetTypedComponent(t, c, rgba[c]);
    }
  }
  grid->GetCellData()->AddArray(colors);
  if (options.slicerSpaceField) {
    vtkNew<vtkStringArray> space;
    space->SetName("SPACE");
    space->InsertNextValue("LPS");
    grid->GetFieldData()->AddArray(space);
  }
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetInputData(grid);
  writer->SetWriteToOutputString(true);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();  // raw bytes: a third smaller than base64
  writer->SetCompressorTypeToZLib();
  if (writer->Write() != 1) throw OutputError(path + ": VTK could not serialise the mesh");
  const std::string text = writer->GetOutputString();
  writeFileAtomically(path, [&](std::ostream& out) { out.write(text.data(), static_cast<std::streamsize>(text.size())); });
}

void writeVtkLegacy(const TetMesh& mesh, const std::string& path) {
  vtkNew<vtkUnstructuredGrid> grid = makeGrid(mesh);
  vtkNew<vtkUnstructuredGridWriter> writer;
  writer->SetInputData(grid);
  // Version 4.2 is what meshio 5, older ParaView and most third-party readers parse;
  // binary keeps every double exact.
  writer->SetFileVersion(vtkUnstructuredGridWriter::VTK_LEGACY_READER_VERSION_4_2);
  writer->SetFileTypeToBinary();
  writer->SetHeader("DSCSeg labelled tetrahedral mesh, LPS mm");
  writer->WriteToOutputStringOn();
  if (writer->Write() != 1) throw OutputError(path + ": VTK could not serialise the mesh");
  const char* data = writer->GetOutputString();
  const auto length = static_cast<std::streamsize>(writer->GetOutputStringLength());
  writeFileAtomically(path, [&](std::ostream& out) { out.write(data, length); });
}

}  // namespace dsc::detail
