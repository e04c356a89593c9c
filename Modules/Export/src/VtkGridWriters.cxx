// .vtu (3D Slicer) and legacy .vtk. VTK serialises into a string and our own staged
// stream writes it, so the atomic-write and full-disk handling is the same as for every
// other format (and VTK's writers never touch the destination themselves).
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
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

#include <algorithm>
#include <cmath>

#include "dsc/StagedFile.h"
#include "ParallelZLibCompressor.h"
#include "Writers.h"
#include "dsc/Error.h"
#include "dsc/Parallel.h"
#include "dsc/export/PhasePalette.h"

namespace dsc::detail {
namespace {

// The arrays filled through their pointers on all threads: a 512^3 scan's mesh has
// tens of millions of tetrahedra, and VTK's per-element setters are calls each.
vtkNew<vtkUnstructuredGrid> makeGrid(const TetMesh& mesh) {
  constexpr std::size_t kGrain = 1 << 15;
  const std::size_t np = mesh.points.size(), nt = mesh.tets.size();
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkDoubleArray> xyz;  // LPS mm, full precision
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(static_cast<vtkIdType>(np));
  double* px = xyz->GetPointer(0);
  parallelFor(np, kGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
      for (int a = 0; a < 3; ++a) px[3 * i + static_cast<std::size_t>(a)] = mesh.points[i][static_cast<std::size_t>(a)];
  });
  vtkNew<vtkPoints> points;
  points->SetData(xyz);
  grid->SetPoints(points);
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(nt + 1));
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(4 * nt));
  vtkIdType* po = offsets->GetPointer(0);
  vtkIdType* pc = connectivity->GetPointer(0);
  vtkNew<vtkIntArray> labels;
  labels->SetName("labels");
  labels->SetNumberOfValues(static_cast<vtkIdType>(mesh.labels.size()));
  int* pl = labels->GetPointer(0);
  parallelFor(nt, kGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t t = begin; t < end; ++t) {
      po[t] = static_cast<vtkIdType>(4 * t);
      for (std::size_t k = 0; k < 4; ++k) pc[4 * t + k] = mesh.tets[t][k];
      if (t < mesh.labels.size()) pl[t] = mesh.labels[t];
    }
  });
  po[nt] = static_cast<vtkIdType>(4 * nt);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  grid->SetCells(VTK_TETRA, cells);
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
  unsigned char* rgbaOf = colors->GetPointer(0);
  for (const ExportPhase& p : phases) {
    const unsigned char rgba[4] = {toByte(p.rgba[0]), toByte(p.rgba[1]), toByte(p.rgba[2]), toByte(p.rgba[3])};
    parallelFor(p.tets.size(), std::size_t{1} << 15, [&](std::size_t begin, std::size_t end) {
      for (std::size_t k = begin; k < end; ++k) std::copy(rgba, rgba + 4, rgbaOf + 4 * static_cast<std::size_t>(p.tets[k]));
    });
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
  // zlib, deflated on all threads in blocks large enough to give every thread pieces.
  vtkNew<ParallelZLibCompressor> zlib;
  zlib->SetCompressionLevel(writer->GetCompressionLevel());  // the writer's default, 5
  writer->SetCompressor(zlib);
  writer->SetBlockSize(std::size_t{1} << 25);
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
