// Rasterising the mesh to a label map: voxel centres get the label of the containing
// tetrahedron (compared with the analytic region function), ties go to the smallest
// label, and a grid inside the mesh leaves no voxel uncovered.
#include <gtest/gtest.h>

#include <fstream>

#include "ExportTestMeshes.h"
#include "dsc/Error.h"
#include "dsc/export/ColourTable.h"
#include "dsc/export/LabelRasterizer.h"
#include "dsc/export/PhasePalette.h"

namespace dsc {
namespace {

std::array<double, 3> voxelCentre(const ImageGeometry& g, int i, int j, int k) {
  const double s[3] = {i * g.spacing[0], j * g.spacing[1], k * g.spacing[2]};
  std::array<double, 3> p{};
  for (int r = 0; r < 3; ++r) {
    p[r] = g.origin[r] + g.direction[3 * r] * s[0] + g.direction[3 * r + 1] * s[1] + g.direction[3 * r + 2] * s[2];
  }
  return p;
}

// Distance (in box coordinates) from p to the nearest interface or box face.
double marginToInterfaces(const std::array<double, 3>& p) {
  double m = std::abs(p[0] - 1.0);
  if (p[0] > 1.0) m = std::min(m, std::abs(p[2] - 0.5));
  for (int a = 0; a < 3; ++a) m = std::min({m, std::abs(p[a]), std::abs(p[a] - (a == 0 ? 2.0 : 1.0))});
  return m;
}

bool insideBox(const std::array<double, 3>& p) {
  return p[0] >= 0 && p[0] <= 2 && p[1] >= 0 && p[1] <= 1 && p[2] >= 0 && p[2] <= 1;
}

// A grid aligned with the (transformed) box: voxel centres at ((i+1/2) hx, ...) in box
// coordinates, so every centre is inside and none is on an interface.
ImageGeometry alignedGrid(const test::PhysicalTransform& t, std::array<int, 3> size) {
  ImageGeometry g;
  g.size = size;
  const double h[3] = {2.0 / size[0], 1.0 / size[1], 1.0 / size[2]};
  for (int a = 0; a < 3; ++a) g.spacing[a] = h[a] * t.scale[a];
  g.direction = t.rotation;
  g.origin = t.apply({h[0] / 2, h[1] / 2, h[2] / 2});
  return g;
}

TEST(RasterizeLabels, AlignedGridMatchesRegionsAndCoversEverything) {
  for (bool rotated : {false, true}) {
    test::PhysicalTransform t;
    t.rotation = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    t.scale = {1, 1, 1};
    t.translation = {0, 0, 0};
    if (rotated) t = test::PhysicalTransform::example();
    const TetMesh mesh = test::transformed(test::kuhnBox(4), t);
    const ImageGeometry g = alignedGrid(t, {10, 7, 6});
    const LabelRasterization r = rasterizeLabelsCounted(mesh, g);
    EXPECT_EQ(r.uncoveredVoxels, 0u);
    ASSERT_EQ(r.labels.geometry, g);
    ASSERT_EQ(r.labels.voxels.size(), g.voxelCount());
    for (int k = 0; k < g.size[2]; ++k) {
      for (int j = 0; j < g.size[1]; ++j) {
        for (int i = 0; i < g.size[0]; ++i) {
          const auto p = t.invert(voxelCentre(g, i, j, k));
          ASSERT_EQ(r.labels.at(i, j, k), test::boxLabel(p)) << i << ' ' << j << ' ' << k << (rotated ? " rotated" : "");
        }
      }
    }
  }
}

TEST(RasterizeLabels, ObliqueGridCountsCentresOutsideTheMesh) {
  // The image axes are not the mesh's: a different rotation and spacing, part of the
  // grid outside the mesh.
  const test::PhysicalTransform t = test::PhysicalTransform::example();
  const TetMesh mesh = test::transformed(test::kuhnBox(4), t);
  ImageGeometry g;
  g.size = {23, 17, 19};
  g.spacing = {0.21, 0.13, 0.17};
  const double c = std::cos(0.3), s = std::sin(0.3);
  g.direction = {c, -s, 0, s, c, 0, 0, 0, 1};
  g.origin = t.apply({1.0, 0.5, 0.5});
  for (int a = 0; a < 3; ++a) g.origin[a] -= 0.5 * g.size[a] * g.spacing[a];
  const LabelRasterization r = rasterizeLabelsCounted(mesh, g);
  std::size_t outside = 0, checked = 0;
  for (int k = 0; k < g.size[2]; ++k) {
    for (int j = 0; j < g.size[1]; ++j) {
      for (int i = 0; i < g.size[0]; ++i) {
        const auto p = t.invert(voxelCentre(g, i, j, k));
        if (marginToInterfaces(p) < 1e-9) continue;  // ties are tested apart
        if (!insideBox(p)) {
          ++outside;
          EXPECT_EQ(r.labels.at(i, j, k), 0);
          continue;
        }
        ++checked;
        ASSERT_EQ(r.labels.at(i, j, k), test::boxLabel(p)) << i << ' ' << j << ' ' << k;
      }
    }
  }
  EXPECT_GT(outside, 0u);
  EXPECT_GT(checked, 500u);
  EXPECT_EQ(r.uncoveredVoxels, outside);
}

TEST(RasterizeLabels, CentresOnInterfacesTakeTheSmallestLabel) {
  // Spacing 0.25 from the origin: centres fall exactly on x = 1 (labels 0|1, 0|2), on
  // z = 0.5 (1|2), on tetrahedron faces inside each cube and on the box faces.
  const TetMesh mesh = test::kuhnBox(2);
  ImageGeometry g;
  g.size = {9, 5, 5};
  g.spacing = {0.25, 0.25, 0.25};
  const LabelRasterization r = rasterizeLabelsCounted(mesh, g);
  EXPECT_EQ(r.uncoveredVoxels, 0u);
  for (int k = 0; k < 5; ++k) {
    for (int j = 0; j < 5; ++j) {
      for (int i = 0; i < 9; ++i) {
        ASSERT_EQ(r.labels.at(i, j, k), test::boxLabel({0.25 * i, 0.25 * j, 0.25 * k})) << i << ' ' << j << ' ' << k;
      }
    }
  }
  // Tetrahedron order does not matter.
  TetMesh reversed = mesh;
  std::reverse(reversed.tets.begin(), reversed.tets.end());
  std::reverse(reversed.labels.begin(), reversed.labels.end());
  EXPECT_EQ(rasterizeLabels(reversed, g).voxels, r.labels.voxels);
}

TEST(RasterizeLabels, RefusesWhatALabelMapCannotHold) {
  TetMesh mesh = test::kuhnBox(1);
  ImageGeometry g;
  g.size = {4, 2, 2};
  mesh.labels[0] = 256;
  EXPECT_THROW(rasterizeLabels(mesh, g), ParameterError);
  mesh.labels[0] = 0;
  g.size = {0, 2, 2};
  EXPECT_THROW(rasterizeLabels(mesh, g), ParameterError);
  g.size = {4, 2, 2};
  g.direction = {1, 0, 0, 1, 0, 0, 0, 0, 1};
  EXPECT_THROW(rasterizeLabels(mesh, g), ParameterError);
}

TEST(ColourTable, SlicerFormat) {
  test::TempDir dir;
  std::vector<PhaseInfo> phases = defaultPhases(3, {"background", "bone", "soft tissue"});
  phases[1].rgba = {1.0, 0.5, 0.0, 1.0};
  writeColourTable(phases, dir.file("labels.ctbl"));
  std::ifstream in(dir.file("labels.ctbl"));
  std::string line;
  std::vector<std::string> data;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    data.push_back(line);
  }
  ASSERT_EQ(data.size(), 3u);
  EXPECT_EQ(data[0], "0 background 77 77 77 255");
  EXPECT_EQ(data[1], "1 bone 255 128 0 255");
  EXPECT_EQ(data[2].rfind("2 soft_tissue ", 0), 0u);
  EXPECT_EQ(test::fileCount(dir.path()), 1u);
}

TEST(PhasePalette, DefaultsAreFixedAndNamed) {
  const auto phases = defaultPhases(14, {"", "bone"});
  ASSERT_EQ(phases.size(), 14u);
  EXPECT_EQ(phases[0].name, "phase_0");
  EXPECT_EQ(phases[1].name, "bone");
  EXPECT_EQ(phases[13].name, "phase_13");
  EXPECT_EQ(phases[13].rgba, defaultPhaseColour(1));  // the table repeats after 12 hues
  EXPECT_NE(defaultPhaseColour(1), defaultPhaseColour(2));
  EXPECT_THROW(defaultPhases(-1), ParameterError);
  TetMesh mesh;
  mesh.phases = {PhaseInfo{"", {0, 0, 0, 1}}};
  EXPECT_EQ(phaseOf(mesh, 0).name, "phase_0");
  EXPECT_EQ(phaseOf(mesh, 5).rgba, defaultPhaseColour(5));
}

}  // namespace
}  // namespace dsc
