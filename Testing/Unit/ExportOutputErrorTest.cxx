// Failures leave nothing behind and say which file: unwritable directories, a full
// disk (/dev/full), unknown formats, malformed meshes.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "ExportTestMeshes.h"
#include "dsc/Error.h"
#include "dsc/export/ColourTable.h"
#include "dsc/export/MeshExport.h"
#include "dsc/export/PhasePalette.h"

namespace dsc {
namespace {

const char* kAll[] = {"m.vtu", "m.vtk", "m.msh", "m.inp", "m.mesh", "m.node", "m.feb", "m.xdmf", "m.vtp", "m.stl", "m.obj"};

TEST(ExportErrors, MissingDirectoryIsAnOutputErrorNamingTheFile) {
  test::TempDir dir;
  for (const char* name : kAll) {
    const std::string path = dir.file(std::string("missing/") + name);
    try {
      writeMesh(test::kuhnBox(1), path);
      ADD_FAILURE() << path << " written";
    } catch (const OutputError& e) {
      EXPECT_NE(std::string(e.what()).find(dir.file("missing/")), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(test::fileCount(dir.path()), 0u);
}

TEST(ExportErrors, ReadOnlyDirectoryLeavesNoFile) {
  test::TempDir dir;
  const std::filesystem::path ro = dir.path() / "ro";
  std::filesystem::create_directory(ro);
  ::chmod(ro.c_str(), 0555);
  // root ignores permissions; then there is nothing to test here.
  if (::access(ro.c_str(), W_OK) == 0) {
    ::chmod(ro.c_str(), 0755);
    GTEST_SKIP() << "running as root: permissions are not enforced";
  }
  for (const char* name : kAll) {
    EXPECT_THROW(writeMesh(test::kuhnBox(1), (ro / name).string()), OutputError) << name;
  }
  EXPECT_THROW(writeColourTable(defaultPhases(2), (ro / "c.ctbl").string()), OutputError);
  EXPECT_EQ(test::fileCount(ro), 0u);
  ::chmod(ro.c_str(), 0755);
}

TEST(ExportErrors, FullDiskIsDetected) {
  if (::access("/dev/full", W_OK) != 0) GTEST_SKIP() << "/dev/full not writable here";
  for (const char* format : {".vtu", ".vtk", ".msh", ".inp", ".mesh", ".feb", ".obj", ".vtp"}) {
    MeshExportOptions options;
    options.format = format;
    try {
      writeMesh(test::kuhnBox(2), "/dev/full", options);
      ADD_FAILURE() << format << ": a write to /dev/full succeeded";
    } catch (const OutputError& e) {
      EXPECT_NE(std::string(e.what()).find("/dev/full"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("the disk is full"), std::string::npos) << format << ": " << e.what();
    }
  }
  // XDMF inline, and XDMF+HDF5 (which needs a regular file); the device must survive.
  MeshExportOptions xdmf;
  xdmf.format = ".xdmf";
  xdmf.xdmfData = XdmfHeavyData::Xml;
  EXPECT_THROW(writeMesh(test::kuhnBox(1), "/dev/full", xdmf), OutputError);
  xdmf.xdmfData = XdmfHeavyData::Hdf5;
  try {
    writeMesh(test::kuhnBox(1), "/dev/full", xdmf);
    ADD_FAILURE() << "XDMF+HDF5 written to /dev/full";
  } catch (const OutputError&) {
  } catch (const ParameterError&) {  // a build without HDF5
  }
  EXPECT_FALSE(std::filesystem::exists("/dev/full.h5"));
  EXPECT_THROW(writeColourTable(defaultPhases(2), "/dev/full"), OutputError);
  struct stat st{};
  ASSERT_EQ(::stat("/dev/full", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST(ExportErrors, ExistingFileSurvivesAFailedExport) {
  test::TempDir dir;
  const std::string path = dir.file("m.msh");
  test::writeBytes(path, "old");
  MeshExportOptions bad;
  bad.mshVersion = 3;
  EXPECT_THROW(writeMesh(test::kuhnBox(1), path, bad), ParameterError);
  std::ifstream in(path);
  std::string content;
  in >> content;
  EXPECT_EQ(content, "old");
  EXPECT_EQ(test::fileCount(dir.path()), 1u);
  writeMesh(test::kuhnBox(1), path);  // and a good export replaces it
  EXPECT_GT(std::filesystem::file_size(path), 100u);
  EXPECT_EQ(test::fileCount(dir.path()), 1u);
}

TEST(ExportErrors, UnknownExtensionIsAParameterErrorNamingIt) {
  test::TempDir dir;
  try {
    writeMesh(test::kuhnBox(1), dir.file("m.ply"));
    ADD_FAILURE() << "written";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find(".ply"), std::string::npos) << e.what();
  }
  EXPECT_THROW(writeMesh(test::kuhnBox(1), dir.file("noextension")), ParameterError);
  EXPECT_THROW(writeMesh(test::kuhnBox(1), dir.path().string()), ParameterError);
  EXPECT_EQ(test::fileCount(dir.path()), 0u);
}

TEST(ExportErrors, DirectoryAsOutputIsAnOutputError) {
  test::TempDir dir;
  std::filesystem::create_directory(dir.path() / "d.msh");
  EXPECT_THROW(writeMesh(test::kuhnBox(1), dir.file("d.msh")), OutputError);
}

TEST(ExportErrors, MalformedMeshesAreRefused) {
  test::TempDir dir;
  const std::string path = dir.file("m.msh");
  TetMesh empty;
  EXPECT_THROW(writeMesh(empty, path), ParameterError);
  TetMesh m = test::kuhnBox(1);
  m.labels.pop_back();
  EXPECT_THROW(writeMesh(m, path), ParameterError);
  m = test::kuhnBox(1);
  m.tets[3][1] = 999;
  EXPECT_THROW(writeMesh(m, path), ParameterError);
  m = test::kuhnBox(1);
  std::swap(m.tets[2][0], m.tets[2][1]);  // negatively oriented
  try {
    writeMesh(m, path);
    ADD_FAILURE() << "written";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("tetrahedron 2 is not positively oriented"), std::string::npos) << e.what();
  }
  m = test::kuhnBox(1);
  m.labels[0] = -1;
  EXPECT_THROW(writeMesh(m, path), ParameterError);
  m = test::kuhnBox(1);
  m.points[0][1] = std::nan("");
  EXPECT_THROW(writeMesh(m, path), ParameterError);
  EXPECT_EQ(test::fileCount(dir.path()), 0u);
}

TEST(ExportErrors, ClashingPhaseNamesStayDistinct) {
  if (!test::haveMeshio()) GTEST_SKIP() << "/usr/bin/python3 with meshio not available";
  test::TempDir dir;
  TetMesh m = test::kuhnBox(2);
  m.phases = defaultPhases(3, {"Bone", "bone", "3D"});
  writeMesh(m, dir.file("m.inp"));
  const test::ReadBack r = test::readBack(dir.file("m.inp"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::set<std::string> names;
  for (const auto& t : r.tetList) names.insert(t.first);
  EXPECT_EQ(names, (std::set<std::string>{"BONE", "BONE_1", "PHASE_3D"}));
}

}  // namespace
}  // namespace dsc
