// Every volume format written by writeMesh is read back by a third-party reader
// (meshio; FEBio's XML with Python's parser) and must give the same points,
// tetrahedra (vertex order, hence orientation), labels and coordinates.
#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <limits>

#include "ExportTestMeshes.h"
#include "dsc/Error.h"
#include "dsc/export/MeshExport.h"
#include "dsc/export/PhasePalette.h"

#ifdef DSCSEG_TEST_HDF5
#include <hdf5.h>
#endif

namespace dsc {
namespace {

using test::ReadBack;

// What a format stores as the label of a tetrahedron of `label`, as text.
using LabelText = std::string (*)(const TetMesh&, int);

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string labelNumber(const TetMesh&, int label) { return std::to_string(label); }
std::string gmshTag(const TetMesh&, int label) { return std::to_string(label + 1); }
std::string identifier(const TetMesh& m, int label) {
  std::string n = phaseOf(m, label).name;
  for (char& c : n) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return n;
}
std::string upperIdentifier(const TetMesh& m, int label) { return upper(identifier(m, label)); }

TetMesh namedBox(bool rotated) {
  TetMesh mesh = test::kuhnBox(2);
  if (rotated) mesh = test::transformed(mesh, test::PhysicalTransform::example());
  mesh.phases = defaultPhases(3, {"air", "bone", "soft tissue"});
  return mesh;
}

void expectSameMesh(const TetMesh& mesh, const ReadBack& r, const LabelText& labelText) {
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.points, mesh.points.size());
  ASSERT_EQ(r.tets, mesh.tets.size());
  ASSERT_EQ(r.tetList.size(), mesh.tets.size());
  EXPECT_GT(r.minDet, 0.0) << "a tetrahedron read back is not positively oriented";

  double scale = 0;
  std::array<double, 3> sum{};
  for (const auto& p : mesh.points) {
    for (int a = 0; a < 3; ++a) {
      sum[a] += p[a];
      scale = std::max(scale, std::abs(p[a]));
    }
  }
  const double tol = 1e-9 * scale;
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(r.coordSum[a], sum[a], tol * mesh.points.size());

  // Formats regroup tetrahedra by phase: match each one read to the original with the
  // nearest centroid, then demand the same vertices in the same order and the label.
  std::vector<std::array<double, 3>> centroids(mesh.tets.size());
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    for (int v : mesh.tets[t]) {
      for (int a = 0; a < 3; ++a) centroids[t][a] += mesh.points[v][a] / 4;
    }
  }
  std::vector<int> matched(mesh.tets.size(), 0);
  for (const auto& [label, x] : r.tetList) {
    std::array<double, 3> c{};
    for (int k = 0; k < 4; ++k) {
      for (int a = 0; a < 3; ++a) c[a] += x[3 * k + a] / 4;
    }
    std::size_t best = 0;
    double bestD = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < centroids.size(); ++t) {
      const double d = std::hypot(c[0] - centroids[t][0], c[1] - centroids[t][1], c[2] - centroids[t][2]);
      if (d < bestD) {
        bestD = d;
        best = t;
      }
    }
    ++matched[best];
    for (int k = 0; k < 4; ++k) {
      for (int a = 0; a < 3; ++a) {
        ASSERT_NEAR(x[3 * k + a], mesh.points[mesh.tets[best][k]][a], tol) << "tetrahedron " << best << " vertex " << k;
      }
    }
    EXPECT_EQ(label, labelText(mesh, mesh.labels[best])) << "tetrahedron " << best;
  }
  for (std::size_t t = 0; t < matched.size(); ++t) EXPECT_EQ(matched[t], 1) << "tetrahedron " << t;
}

struct Case {
  const char* name;
  const char* file;
  MeshExportOptions (*options)();
  LabelText labelText;
};

MeshExportOptions defaults() { return {}; }

MeshExportOptions msh22() {
  MeshExportOptions o;
  o.mshVersion = 22;
  return o;
}
MeshExportOptions vtuForMeshio() {
  MeshExportOptions o;
  o.slicerSpaceField = false;
  return o;
}
MeshExportOptions xdmfInline() {
  MeshExportOptions o;
  o.xdmfData = XdmfHeavyData::Xml;
  return o;
}

class ExportRoundTrip : public ::testing::TestWithParam<std::tuple<Case, bool>> {};

TEST_P(ExportRoundTrip, ThirdPartyReaderSeesTheSameMesh) {
  const auto& [c, rotated] = GetParam();
  if (std::string(c.file).find(".feb") == std::string::npos && !test::haveMeshio()) {
    GTEST_SKIP() << "/usr/bin/python3 with meshio not available";
  }
  test::TempDir dir;
  const TetMesh mesh = namedBox(rotated);
  const std::string file = dir.file(c.file);
  writeMesh(mesh, file, c.options());
  expectSameMesh(mesh, test::readBack(file), c.labelText);
}

INSTANTIATE_TEST_SUITE_P(
    Formats, ExportRoundTrip,
    ::testing::Combine(::testing::Values(Case{"msh41", "m.msh", defaults, gmshTag}, Case{"msh22", "m.msh", msh22, gmshTag},
                                         Case{"inp", "m.inp", defaults, upperIdentifier},
                                         Case{"medit", "m.mesh", defaults, labelNumber},
                                         Case{"tetgen", "m.node", defaults, labelNumber},
                                         Case{"vtk", "m.vtk", defaults, labelNumber},
                                         Case{"vtu", "m.vtu", vtuForMeshio, labelNumber},
                                         Case{"xdmf", "m.xdmf", xdmfInline, labelNumber},
                                         Case{"feb", "m.feb", defaults, identifier}),
                       ::testing::Bool()),
    [](const auto& testInfo) {
      return std::string(std::get<0>(testInfo.param).name) + (std::get<1>(testInfo.param) ? "_rotated" : "_box");
    });

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(ExportFormats, GmshFileHasNamedPhysicalVolumesAndEntities) {
  test::TempDir dir;
  const TetMesh mesh = namedBox(false);
  writeMesh(mesh, dir.file("m.msh"));
  const std::string text = slurp(dir.file("m.msh"));
  EXPECT_EQ(text.rfind("$MeshFormat\n4.1 0 8\n", 0), 0u);
  EXPECT_NE(text.find("$PhysicalNames\n3\n3 1 \"air\"\n3 2 \"bone\"\n3 3 \"soft_tissue\"\n"), std::string::npos);
  EXPECT_NE(text.find("$Entities\n0 0 0 3\n"), std::string::npos);
}

TEST(ExportFormats, AbaqusFieldsFitCalculiXAndLinesAreShort) {
  test::TempDir dir;
  // A shift that gives coordinates such as -1.2345678901234567e-13 (23 characters at
  // full precision): the field must still fit in 20.
  TetMesh mesh = namedBox(true);
  for (auto& p : mesh.points) p[0] = p[0] * 1e-12 - 1.2345678901234567e-13;
  writeMesh(mesh, dir.file("m.inp"));
  std::ifstream in(dir.file("m.inp"));
  std::string line;
  bool inNodes = false;
  int sets = 0;
  while (std::getline(in, line)) {
    if (line.rfind("*", 0) == 0) inNodes = line == "*NODE";
    if (line.rfind("*ELEMENT, TYPE=C3D4, ELSET=", 0) == 0) ++sets;
    if (line.empty() || !std::isdigit(static_cast<unsigned char>(line[0]))) continue;  // keywords, comments, heading
    std::size_t fields = 0;
    std::istringstream ls(line);
    std::string field;
    while (std::getline(ls, field, ',')) {
      ++fields;
      EXPECT_LE(field.size(), 21u) << line;  // ", " separator plus at most 20 characters
    }
    EXPECT_LE(fields, 8u) << line;
    if (inNodes) {
      EXPECT_EQ(fields, 4u) << line;
    }
  }
  EXPECT_EQ(sets, 3);
}

TEST(ExportFormats, XdmfWithHdf5ReferencesItsSiblingFile) {
  test::TempDir dir;
  const TetMesh mesh = namedBox(true);
  try {
    writeMesh(mesh, dir.file("m.xdmf"));
  } catch (const ParameterError& e) {
    GTEST_SKIP() << e.what();
  }
  const std::string text = slurp(dir.file("m.xdmf"));
  EXPECT_NE(text.find("m.h5:/mesh/topology"), std::string::npos);
  EXPECT_NE(text.find("m.h5:/mesh/geometry"), std::string::npos);
  EXPECT_NE(text.find("<Attribute Name=\"labels\" AttributeType=\"Scalar\" Center=\"Cell\">"), std::string::npos);
  ASSERT_TRUE(std::filesystem::exists(dir.file("m.h5")));
  EXPECT_EQ(test::fileCount(dir.path()), 2u);
#ifdef DSCSEG_TEST_HDF5
  const hid_t file = H5Fopen(dir.file("m.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  std::vector<double> geometry(3 * mesh.points.size());
  std::vector<long long> topology(4 * mesh.tets.size());
  std::vector<int> labels(mesh.tets.size());
  const auto read = [&](const char* name, hid_t type, void* data) {
    const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
    ASSERT_GE(set, 0) << name;
    const hid_t space = H5Dget_space(set);
    EXPECT_EQ(H5Sget_simple_extent_npoints(space),
              static_cast<hssize_t>(type == H5T_NATIVE_DOUBLE ? geometry.size()
                                                              : (type == H5T_NATIVE_LLONG ? topology.size() : labels.size())));
    H5Sclose(space);
    EXPECT_GE(H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), 0) << name;
    H5Dclose(set);
  };
  read("/mesh/geometry", H5T_NATIVE_DOUBLE, geometry.data());
  read("/mesh/topology", H5T_NATIVE_LLONG, topology.data());
  read("/mesh/labels", H5T_NATIVE_INT, labels.data());
  H5Fclose(file);
  for (std::size_t v = 0; v < mesh.points.size(); ++v) {
    for (int a = 0; a < 3; ++a) EXPECT_EQ(geometry[3 * v + a], mesh.points[v][a]);
  }
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    for (int k = 0; k < 4; ++k) EXPECT_EQ(topology[4 * t + k], mesh.tets[t][k]);
    EXPECT_EQ(labels[t], mesh.labels[t]);
  }
#endif
}

TEST(ExportFormats, TetGenWritesNodeAndEle) {
  test::TempDir dir;
  writeMesh(namedBox(false), dir.file("m.node"));
  EXPECT_TRUE(std::filesystem::exists(dir.file("m.node")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("m.ele")));
  EXPECT_EQ(test::fileCount(dir.path()), 2u);
}

TEST(ExportFormats, FebioHasDomainsAndMaterialsPerPhase) {
  test::TempDir dir;
  writeMesh(namedBox(false), dir.file("m.feb"));
  const std::string text = slurp(dir.file("m.feb"));
  EXPECT_NE(text.find("<febio_spec version=\"4.0\">"), std::string::npos);
  EXPECT_NE(text.find("<Nodes name=\"all\">"), std::string::npos);
  for (const char* name : {"air", "bone", "soft_tissue"}) {
    EXPECT_NE(text.find("<Elements type=\"tet4\" name=\"" + std::string(name) + "\">"), std::string::npos);
    EXPECT_NE(text.find("<SolidDomain name=\"" + std::string(name) + "\" mat=\"" + name + "\"/>"), std::string::npos);
    EXPECT_NE(text.find("name=\"" + std::string(name) + "\" type=\"neo-Hookean\""), std::string::npos);
  }
}

TEST(ExportFormats, SupportedExtensions) {
  for (const char* p : {"a.vtu", "a.VTK", "dir/a.msh", ".inp", "a.mesh", "a.node", "a.feb", "a.xdmf", "a.vtp", "a.stl",
                        "a.obj"}) {
    EXPECT_TRUE(isSupportedMeshExtension(p)) << p;
  }
  for (const char* p : {"a.ply", "a", "a.ele", "a.nrrd", "msh"}) EXPECT_FALSE(isSupportedMeshExtension(p)) << p;
}

}  // namespace
}  // namespace dsc
