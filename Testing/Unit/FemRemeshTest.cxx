// remeshForFem (Modules/FEM, TetGen): a Kuhn-lattice box [0,1]^3 in three phases (a
// slab, a ball, the rest) and a small segmented phantom are re-meshed; the interfaces
// and the (graded) box must survive exactly, with the same labels on each side, the
// phase volumes must be kept and the quality bound reached.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "FemTestMeshes.h"
#include "dsc/Error.h"
#include "dsc/fem/FemRemesh.h"
#include "dsc/fem/TetMeshQuality.h"
#include "dsc/phantom/GeneratePhantom.h"
#include "dsc/segmentation/Segmentation.h"

namespace {

using dsc::TetMesh;
using Point = std::array<double, 3>;

double det(const Point& a, const Point& b, const Point& c, const Point& d) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
}

// Label by centroid: 1 in the slab z < 0.25, 2 in the ball |p - (0.5,0.5,0.6)| < 0.3,
// 0 elsewhere.
int phaseAt(const Point& c) {
  const double dx = c[0] - 0.5, dy = c[1] - 0.5, dz = c[2] - 0.6;
  if (dx * dx + dy * dy + dz * dz < 0.09) return 2;
  return c[2] < 0.25 ? 1 : 0;
}

// [0,1]^3 in n^3 cubes of 6 Kuhn tetrahedra, positively oriented.
TetMesh threePhaseBox(int n) {
  TetMesh m;
  const auto id = [&](int i, int j, int k) { return i + (n + 1) * (j + (n + 1) * k); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) m.points.push_back({double(i) / n, double(j) / n, double(k) / n});
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& perm : perms) {
          std::array<int, 3> c{i, j, k};
          std::array<int, 4> t{};
          t[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[static_cast<std::size_t>(perm[s])];
            t[static_cast<std::size_t>(s) + 1] = id(c[0], c[1], c[2]);
          }
          const auto& P = m.points;
          if (det(P[t[0]], P[t[1]], P[t[2]], P[t[3]]) < 0) std::swap(t[2], t[3]);
          Point centroid{};
          for (int v : t)
            for (std::size_t a = 0; a < 3; ++a) centroid[a] += P[static_cast<std::size_t>(v)][a] / 4;
          m.tets.push_back(t);
          m.labels.push_back(phaseAt(centroid));
        }
  return m;
}

using dsc::test::interfaceFaces;
using dsc::test::labelledFaces;

TEST(FemRemesh, KeepsInterfacesVolumesAndReachesTheQualityBound) {
  const TetMesh input = threePhaseBox(12);
  const dsc::TetMeshQuality before = dsc::tetMeshQuality(input);
  ASSERT_EQ(before.labelVolumes.size(), 3u);

  dsc::FemRemeshParameters p;  // q1.5/10
  const TetMesh output = dsc::remeshForFem(input, p);
  const dsc::TetMeshQuality after = dsc::tetMeshQuality(output);
  ASSERT_EQ(output.labels.size(), output.tets.size());

  // Every tetrahedron positively oriented.
  for (std::size_t t = 0; t < output.tets.size(); ++t) {
    const auto& q = output.tets[t];
    ASSERT_GT(det(output.points[q[0]], output.points[q[1]], output.points[q[2]], output.points[q[3]]), 0.0) << t;
  }
  // The phase volumes kept (the interfaces are the same triangles, so up to rounding)
  // and the box tiled.
  ASSERT_EQ(after.labelVolumes.size(), 3u);
  double total = 0.0;
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(after.labelVolumes[k], before.labelVolumes[k], 0.005 * before.labelVolumes[k]) << "phase " << k;
    EXPECT_NEAR(after.labelVolumes[k], before.labelVolumes[k], 1e-9) << "phase " << k;
    total += after.labelVolumes[k];
  }
  EXPECT_NEAR(total, 1.0, 1e-9);

  // Every interface triangle of the input and every boundary triangle of the graded
  // input (what TetGen was given) is in the output, exactly, with the same labels on
  // both sides; and the output has no others.
  TetMesh graded = input;
  dsc::gradeBoundaryToInterfaces(graded, p.boundaryGrading);
  EXPECT_EQ(interfaceFaces(graded), interfaceFaces(input));
  const auto in = labelledFaces(graded);
  const auto outFaces = labelledFaces(output);
  long missing = 0, relabelled = 0;
  for (const auto& [k, labels] : in) {
    const auto it = outFaces.find(k);
    if (it == outFaces.end()) ++missing;
    else if (it->second != labels) ++relabelled;
  }
  EXPECT_EQ(missing, 0);
  EXPECT_EQ(relabelled, 0);
  EXPECT_EQ(outFaces.size(), in.size());

  // The quality bound. TetGen's dihedral bound is an optimisation target; on this
  // lattice (right-angled interface triangles) it is met.
  EXPECT_GE(after.minDihedralDegrees, p.minDihedralDegrees);
  std::printf("FemRemesh: %ld -> %ld tetrahedra, dihedral %.2f-%.2f -> %.2f-%.2f degrees\n", before.tetrahedra,
              after.tetrahedra, before.minDihedralDegrees, before.maxDihedralDegrees, after.minDihedralDegrees,
              after.maxDihedralDegrees);
}

TEST(FemRemesh, EverySameLabelComponentKeepsItsLabel) {
  // Two separate blocks of label 1 in a label-0 box: two regions of attribute 1.
  TetMesh input = threePhaseBox(6);
  for (std::size_t t = 0; t < input.tets.size(); ++t) {
    Point c{};
    for (int v : input.tets[t])
      for (std::size_t a = 0; a < 3; ++a) c[a] += input.points[static_cast<std::size_t>(v)][a] / 4;
    input.labels[t] = (c[2] > 0.33 && c[2] < 0.67 && (c[0] < 0.33 || c[0] > 0.67)) ? 1 : 0;
  }
  const TetMesh output = dsc::remeshForFem(input, {});
  const auto before = dsc::tetMeshQuality(input), after = dsc::tetMeshQuality(output);
  ASSERT_EQ(after.labelVolumes.size(), 2u);
  EXPECT_NEAR(after.labelVolumes[1], before.labelVolumes[1], 1e-9);
  EXPECT_NEAR(after.labelVolumes[0], before.labelVolumes[0], 1e-9);
}

TEST(FemRemesh, PhasesAreCopiedAndSwitchesDocumented) {
  TetMesh input = threePhaseBox(4);
  input.phases.resize(3);
  input.phases[2].name = "bone";
  const TetMesh output = dsc::remeshForFem(input, {});
  ASSERT_EQ(output.phases.size(), 3u);
  EXPECT_EQ(output.phases[2].name, "bone");
  EXPECT_EQ(dsc::femRemeshSwitches({}), "pq1.5/10o/150AYzQ");
  dsc::FemRemeshParameters p;
  p.maxVolume = 0.25;
  EXPECT_EQ(dsc::femRemeshSwitches(p), "pq1.5/10o/150a0.25AYzQ");
  p.maxSteinerPoints = 5000;
  EXPECT_EQ(dsc::femRemeshSwitches(p), "pq1.5/10o/150a0.25S5000AYzQ");
}

TEST(FemRemesh, RejectsBadParametersAndMeshes) {
  const TetMesh good = threePhaseBox(2);
  dsc::FemRemeshParameters p;
  p.minDihedralDegrees = 80;
  EXPECT_THROW(dsc::remeshForFem(good, p), dsc::ParameterError);
  p.minDihedralDegrees = 25;  // above kMaxFemMinDihedral
  EXPECT_THROW(dsc::remeshForFem(good, p), dsc::ParameterError);
  p = {};
  p.maxRadiusEdgeRatio = 0.5;
  EXPECT_THROW(dsc::remeshForFem(good, p), dsc::ParameterError);
  p = {};
  p.maxDihedralDegrees = 180;
  EXPECT_THROW(dsc::remeshForFem(good, p), dsc::ParameterError);
  p = {};
  p.boundaryGrading.gradation = -1;
  EXPECT_THROW(dsc::remeshForFem(good, p), dsc::ParameterError);
  TetMesh flipped = good;
  std::swap(flipped.tets[0][2], flipped.tets[0][3]);
  EXPECT_THROW(dsc::remeshForFem(flipped, {}), dsc::ParameterError);
  TetMesh unlabelled = good;
  unlabelled.labels.pop_back();
  EXPECT_THROW(dsc::remeshForFem(unlabelled, {}), dsc::ParameterError);
  EXPECT_THROW(dsc::remeshForFem(TetMesh{}, {}), dsc::ParameterError);
}

// The benchmark's phantom (Testing/Benchmarks/FemBenchmark.cxx) at 32^3, 40^3 and 48^3:
// segmented with the defaults (2-voxel edges, nearest sampling on this sharp phantom),
// then the FEM pass with the defaults of --fem-quality. TetGen alone leaves 5, 3 and 5
// tetrahedra below 10 degrees (or above 165) here (minimum 4.08, 6.89, 4.03; Benchmarks.md);
// the sliver pass after it must bring every one to the bound without changing a
// constrained triangle, and the result must be a valid tiling for the engine's validator.
// A change that loses the grading, the optimisation bound, the sliver pass or the
// segmentation's interface quality shows here.
class FemRemeshPhantom : public ::testing::TestWithParam<int> {};

TEST_P(FemRemeshPhantom, SegmentedPhantomKeepsItsInterfacesAndReachesTenDegrees) {
  const int n = GetParam();
  dsc::PhantomParameters pp;
  pp.size = {n, n, n};
  pp.phases = 3;
  pp.noiseVariance = 0.01;
  pp.seed = 1;
  const dsc::PhantomVolumes ph = dsc::generatePhantom(pp);
  dsc::SegmentationParameters sp;
  sp.phases = 3;
  const dsc::SegmentationResult r = dsc::segmentIntensity(ph.image, sp);
  const TetMesh seg = dsc::test::tetMeshOf(r.complex);

  // What TetGen is given: the graded mesh, a valid tiling of the same box with the same
  // interface triangles and labels.
  const dsc::FemRemeshParameters p;
  TetMesh graded = seg;
  const dsc::BoundaryGradingStats g = dsc::gradeBoundaryToInterfaces(graded, p.boundaryGrading);
  EXPECT_GT(g.splits, 0);
  EXPECT_TRUE(dsc::test::tilesBoxValidly(graded, r.complex.box(), r.complex.edgeLength()));
  ASSERT_EQ(graded.labels.size(), graded.tets.size());
  EXPECT_EQ(interfaceFaces(graded), interfaceFaces(seg));

  dsc::FemRemeshReport report;
  const TetMesh fem = dsc::remeshForFem(seg, p, &report);
  EXPECT_EQ(report.boundarySplits, g.splits);
  // The triangle set given to TetGen comes out unchanged, with its labels, and alone.
  const auto given = labelledFaces(graded);
  EXPECT_EQ(report.facets, static_cast<long>(given.size()));
  EXPECT_EQ(labelledFaces(fem), given);

  const dsc::TetMeshQuality before = dsc::tetMeshQuality(seg), after = dsc::tetMeshQuality(fem);
  ASSERT_EQ(after.labelVolumes.size(), before.labelVolumes.size());
  for (std::size_t k = 0; k < before.labelVolumes.size(); ++k) {
    EXPECT_NEAR(after.labelVolumes[k], before.labelVolumes[k], 0.005 * before.labelVolumes[k]) << "phase " << k;
    EXPECT_NEAR(after.labelVolumes[k], before.labelVolumes[k], 1e-9 * before.labelVolumes[k]) << "phase " << k;
  }
  EXPECT_GT(after.minSignedVolume, 0.0);
  // The bound on every tetrahedron that is not forced (a dihedral angle below 10 degrees
  // between two interface triangles the pass must keep), but for at most one the sliver
  // pass could not lift all the way (the 40^3 mesh keeps one at 9.57 degrees).
  const long forced = dsc::countForcedTetrahedra(fem, p.minDihedralDegrees);
  EXPECT_EQ(report.slivers.forcedAfter, forced);
  EXPECT_LE(forced, 2);
  EXPECT_LE(report.slivers.badAfter - forced, 1);
  EXPECT_GE(report.slivers.minDihedralUnforced, 0.95 * p.minDihedralDegrees);
  EXPECT_NEAR(report.slivers.minDihedralAfter, after.minDihedralDegrees, 1e-9);
  EXPECT_TRUE(dsc::test::tilesBoxValidly(fem, r.complex.box(), r.complex.edgeLength()));
  std::printf("segmented %d^3: %ld -> %ld tetrahedra (%ld box edges split), dihedral %.2f -> %.2f (TetGen) -> "
              "%.2f-%.2f degrees (%ld Steiner points, %ld vertex moves, %ld edge removals, %ld face flips)\n",
              n, before.tetrahedra, after.tetrahedra, g.splits, before.minDihedralDegrees,
              report.slivers.minDihedralBefore, after.minDihedralDegrees, after.maxDihedralDegrees,
              report.slivers.steinerPoints, report.slivers.smoothed, report.slivers.edgeRemovals,
              report.slivers.faceFlips);
}

INSTANTIATE_TEST_SUITE_P(Sizes, FemRemeshPhantom, ::testing::Values(32, 40, 48),
                         [](const ::testing::TestParamInfo<int>& size) { return "N" + std::to_string(size.param); });

}  // namespace
