// The 3D Slicer .vtu read by VTK's own reader (what Slicer uses): labels as active int
// cell scalars, SPACE = "LPS", RGBA colours; the independent mesh checker accepts it.
#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkCellTypes.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <cmath>
#include <filesystem>

#include "ExportTestMeshes.h"
#include "dsc/export/MeshExport.h"
#include "dsc/export/PhasePalette.h"

namespace dsc {
namespace {

TEST(ExportVtu, SlicerReadsLabelsSpaceAndColours) {
  test::TempDir dir;
  TetMesh mesh = test::transformed(test::kuhnBox(2), test::PhysicalTransform::example());
  mesh.phases = defaultPhases(3);
  mesh.phases[2].rgba = {1.0, 0.0, 0.5, 0.25};
  writeMesh(mesh, dir.file("m.vtu"));

  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(dir.file("m.vtu").c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  ASSERT_EQ(grid->GetNumberOfPoints(), static_cast<vtkIdType>(mesh.points.size()));
  ASSERT_EQ(grid->GetNumberOfCells(), static_cast<vtkIdType>(mesh.tets.size()));
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c) ASSERT_EQ(grid->GetCellType(c), VTK_TETRA);
  for (vtkIdType v = 0; v < grid->GetNumberOfPoints(); ++v) {
    double p[3];
    grid->GetPoint(v, p);
    for (int a = 0; a < 3; ++a) ASSERT_EQ(p[a], mesh.points[v][a]);  // doubles, bit for bit
  }

  vtkDataArray* scalars = grid->GetCellData()->GetScalars();
  ASSERT_NE(scalars, nullptr) << "no active cell scalars";
  EXPECT_STREQ(scalars->GetName(), "labels");
  ASSERT_NE(vtkIntArray::SafeDownCast(scalars), nullptr) << "labels must be int";
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c) EXPECT_EQ(scalars->GetTuple1(c), mesh.labels[c]);

  auto* space = vtkStringArray::SafeDownCast(grid->GetFieldData()->GetAbstractArray("SPACE"));
  ASSERT_NE(space, nullptr) << "no SPACE field";
  ASSERT_EQ(space->GetNumberOfValues(), 1);
  EXPECT_EQ(space->GetValue(0), "LPS");

  auto* colors = vtkUnsignedCharArray::SafeDownCast(grid->GetCellData()->GetArray("colors"));
  ASSERT_NE(colors, nullptr) << "no unsigned char cell array colors";
  ASSERT_EQ(colors->GetNumberOfComponents(), 4);
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c) {
    const auto& rgba = mesh.phases[mesh.labels[c]].rgba;
    for (int k = 0; k < 4; ++k) EXPECT_EQ(colors->GetTypedComponent(c, k), std::lround(rgba[k] * 255));
  }
}

TEST(ExportVtu, OptionOmitsSpaceForMeshio) {
  test::TempDir dir;
  MeshExportOptions options;
  options.slicerSpaceField = false;
  writeMesh(test::kuhnBox(1), dir.file("m.vtu"), options);
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(dir.file("m.vtu").c_str());
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetFieldData()->GetAbstractArray("SPACE"), nullptr);
  EXPECT_NE(reader->GetOutput()->GetCellData()->GetArray("labels"), nullptr);
}

TEST(ExportVtu, LegacyVtkHasLabelsAndNoSpace) {
  test::TempDir dir;
  const TetMesh mesh = test::kuhnBox(2);
  writeMesh(mesh, dir.file("m.vtk"));
  vtkNew<vtkUnstructuredGridReader> reader;
  reader->SetFileName(dir.file("m.vtk").c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  ASSERT_EQ(grid->GetNumberOfCells(), static_cast<vtkIdType>(mesh.tets.size()));
  vtkDataArray* labels = grid->GetCellData()->GetScalars();
  ASSERT_NE(labels, nullptr);
  EXPECT_STREQ(labels->GetName(), "labels");
  EXPECT_EQ(grid->GetFieldData()->GetAbstractArray("SPACE"), nullptr);
  EXPECT_EQ(reader->GetFileMajorVersion(), 4);
  EXPECT_EQ(reader->GetFileMinorVersion(), 2);
}

// The independent checker in ../shared/tools (not part of this repository).
TEST(ExportVtu, IndependentMeshCheckAcceptsTheBox) {
  const std::string checker = DSCSEG_MESHCHECK_SCRIPT;
  if (!std::filesystem::exists(checker)) GTEST_SKIP() << checker << " not present (no ../shared)";
  if (test::runCommand(std::string(test::kPython) + " -c 'import vtk, numpy'").exitCode != 0) {
    GTEST_SKIP() << "/usr/bin/python3 with vtk and numpy not available";
  }
  test::TempDir dir;
  writeMesh(test::kuhnBox(2), dir.file("box.vtu"));
  const test::CommandResult r = test::runCommand(std::string(test::kPython) + " '" + checker + "' '" + dir.file("box.vtu") + "'");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("\"space_field\": true"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace dsc
