// DSCSegmentation --fem-quality end to end: with the TetGen component the mesh outputs
// hold the re-meshed mesh and --stats records the pass; without it the option is refused
// with one line before any work.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "TestSupport.h"

namespace {

using dsc::test::binDir;
using dsc::test::runCommand;
using dsc::test::TempDir;

#ifdef DSCSEG_HAVE_TETGEN
std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}
#endif

TEST(CLIFemQuality, RemeshesOrRefuses) {
  TempDir dir;
  const std::string image = dir.file("img.nrrd"), mesh = dir.file("out.vtu"), stats = dir.file("s.json");
  ASSERT_EQ(runCommand(binDir() + "/DSCPhantom --size 24 --noise-variance 0.01 " + image + " " + dir.file("lab.nrrd"))
                .exitCode,
            0);
  const auto r = runCommand(binDir() + "/DSCSegmentation " + image + " " + mesh + " --fem-quality --stats " + stats +
                            " --export " + dir.file("out.msh") + " --quiet");
#ifdef DSCSEG_HAVE_TETGEN
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string js = slurp(stats);
  EXPECT_NE(js.find("\"fem_quality\": {\"tetgen_switches\": \"pq1.5/10o/150S100000AYzQ\""), std::string::npos) << js;
  // The sliver pass's account: on this phantom it leaves nothing below the bound.
  EXPECT_NE(js.find("\"sliver_removal\": {\"bad_before\": "), std::string::npos) << js;
  EXPECT_NE(js.find("\"bad_after\": 0, \"forced\": 0,"), std::string::npos) << js;
  EXPECT_NE(js.find("\"boundary_edges_split\": "), std::string::npos) << js;
  EXPECT_TRUE(std::ifstream(mesh).good());
  EXPECT_TRUE(std::ifstream(dir.file("out.msh")).good());
  // Bad bounds are refused at parse time.
  EXPECT_EQ(runCommand(binDir() + "/DSCSegmentation " + image + " " + mesh + " --fem-quality --fem-min-dihedral 80")
                .exitCode,
            2);
  // A target TetGen cannot reach would make it refine without end: refused at once.
  const auto runaway = runCommand(binDir() + "/DSCSegmentation " + image + " " + mesh +
                                  " --fem-quality --fem-min-dihedral 25");
  EXPECT_EQ(runaway.exitCode, 2) << runaway.output;
  EXPECT_NE(runaway.output.find("[1, 20] degrees"), std::string::npos) << runaway.output;
#else
  EXPECT_NE(r.exitCode, 0);
  EXPECT_EQ(r.output,
            "DSCSegmentation: error: --fem-quality: this build has no TetGen component (configured with "
            "-DDSCSEG_USE_TETGEN=OFF)\n");
  EXPECT_FALSE(std::ifstream(mesh).good());
  EXPECT_FALSE(std::ifstream(stats).good());
#endif
}

}  // namespace
