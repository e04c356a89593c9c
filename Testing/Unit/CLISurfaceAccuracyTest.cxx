// End to end, in world coordinates: a rotated, anisotropic, shifted phantom through
// DSCPhantom and DSCSegmentation to a Medit .mesh, whose interface vertices (points shared
// by tetrahedra of different labels) must lie on the analytic phantom's surfaces,
// rebuilt here from the same PhantomParameters. A wrong spacing, origin or direction
// anywhere between the image and the export moves them by many voxels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "TestSupport.h"
#include "dsc/phantom/DefaultPhantom.h"

namespace {

using dsc::test::runCommand;

std::string quote(const std::string& s) { return "'" + s + "'"; }

struct MeditMesh {
  std::vector<dsc::Point3> points;
  std::vector<std::array<int, 4>> tets;  // 0-based
  std::vector<int> labels;
};

// The subset of Medit's ASCII format the exporter writes: Vertices and Tetrahedra blocks.
MeditMesh readMedit(const std::string& path) {
  MeditMesh m;
  std::ifstream in(path);
  std::string word;
  while (in >> word) {
    if (word == "Vertices") {
      std::size_t n = 0;
      in >> n;
      m.points.resize(n);
      int ref = 0;
      for (auto& p : m.points) in >> p[0] >> p[1] >> p[2] >> ref;
    } else if (word == "Tetrahedra") {
      std::size_t n = 0;
      in >> n;
      m.tets.resize(n);
      m.labels.resize(n);
      for (std::size_t t = 0; t < n; ++t) {
        for (int& v : m.tets[t]) {
          in >> v;
          --v;
        }
        in >> m.labels[t];
      }
    }
  }
  return m;
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

TEST(CLISurfaceAccuracy, InterfaceVerticesLieOnThePhantomSurfacesInWorldCoordinates) {
  dsc::PhantomParameters p;
  p.size = {40, 36, 32};
  p.spacing = {0.8, 0.9, 1.2};
  p.origin = {10, -5, 3};
  p.direction = {0, 1, 0, -1, 0, 0, 0, 0, 1};
  p.noiseVariance = 0.005;
  dsc::test::TempDir dir;
  const std::string image = dir.file("phantom.nrrd"), mesh = dir.file("out.mesh");
  const auto made = runCommand(quote(dsc::test::binDir() + "/DSCPhantom") +
                               " --size 40,36,32 --spacing 0.8,0.9,1.2 --origin 10,-5,3"
                               " --direction 0,1,0,-1,0,0,0,0,1 --noise-variance 0.005 " +
                               quote(image) + " " + quote(dir.file("truth.nrrd")));
  ASSERT_EQ(made.exitCode, 0) << made.output;
  const auto run = runCommand(quote(dsc::test::binDir() + "/DSCSegmentation") + " " + quote(image) + " " +
                              quote(mesh) + " --quiet");
  ASSERT_EQ(run.exitCode, 0) << run.output;

  const MeditMesh m = readMedit(mesh);
  ASSERT_FALSE(m.tets.empty());
  ASSERT_FALSE(m.points.empty());
  std::vector<unsigned> labelBits(m.points.size(), 0);
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    ASSERT_GE(m.labels[t], 0);
    ASSERT_LT(m.labels[t], p.phases);
    for (int v : m.tets[t]) {
      ASSERT_GE(v, 0);
      ASSERT_LT(static_cast<std::size_t>(v), m.points.size());
      labelBits[v] |= 1u << m.labels[t];
    }
  }

  // Distance of an interface vertex to the phantom: the largest |signed distance| to the
  // surfaces of the phases around it (each of them should pass through the vertex).
  const dsc::Phantom phantom = dsc::makeDefaultPhantom(p);
  std::vector<double> dist;
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    const unsigned bits = labelBits[v];
    if ((bits & (bits - 1)) == 0) continue;  // one label: not on an interface
    double d = 0.0;
    for (int k = 0; k < p.phases; ++k)
      if (bits & (1u << k)) d = std::max(d, std::abs(phantom.signedDistance(m.points[v], k)));
    dist.push_back(d);
  }
  ASSERT_GT(dist.size(), 100u);
  const double median = quantile(dist, 0.5), p95 = quantile(dist, 0.95), worst = quantile(dist, 1.0);
  std::printf("%zu interface vertices: distance to the phantom surfaces median %.3f mm, 95th percentile %.3f mm, "
              "max %.3f mm (voxel 0.8 x 0.9 x 1.2 mm)\n",
              dist.size(), median, p95, worst);
  RecordProperty("median_mm", std::to_string(median));
  RecordProperty("p95_mm", std::to_string(p95));
  // The bounds tell a right mesh from one a voxel off (0.8 mm) or in the wrong frame
  // (identity direction): both of those fail the median bound.
  EXPECT_LT(median, 0.4);
  EXPECT_LT(p95, 1.5);
}

}  // namespace
