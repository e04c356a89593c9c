// remeshForFem (Modules/FEM, TetGen): a Kuhn-lattice box [0,1]^3 in three phases (a
// slab, a ball, the rest) is re-meshed; the interfaces and the box must survive exactly,
// with the same labels on each side, the phase volumes must be kept and the quality
// bound reached.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "dsc/Error.h"
#include "dsc/fem/FemRemesh.h"
#include "dsc/fem/TetMeshQuality.h"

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

using TriangleKey = std::array<Point, 3>;  // sorted vertex coordinates
// Interface and boundary triangles with the labels on their two sides (-1: outside),
// smaller label first.
std::map<TriangleKey, std::pair<int, int>> labelledFaces(const TetMesh& m) {
  std::map<TriangleKey, std::vector<int>> uses;
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (int skip = 0; skip < 4; ++skip) {
      TriangleKey k{};
      std::size_t n = 0;
      for (int j = 0; j < 4; ++j)
        if (j != skip) k[n++] = m.points[static_cast<std::size_t>(m.tets[t][static_cast<std::size_t>(j)])];
      std::sort(k.begin(), k.end());
      uses[k].push_back(m.labels[t]);
    }
  std::map<TriangleKey, std::pair<int, int>> out;
  for (const auto& [k, labels] : uses) {
    EXPECT_LE(labels.size(), 2u);
    if (labels.size() == 1) out[k] = {-1, labels[0]};
    else if (labels[0] != labels[1]) out[k] = {std::min(labels[0], labels[1]), std::max(labels[0], labels[1])};
  }
  return out;
}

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

  // Every input interface and boundary triangle is in the output, exactly, with the same
  // labels on both sides; and the output has no others.
  const auto in = labelledFaces(input);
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
  EXPECT_EQ(dsc::femRemeshSwitches({}), "pq1.5/10AYzQ");
  dsc::FemRemeshParameters p;
  p.maxVolume = 0.25;
  EXPECT_EQ(dsc::femRemeshSwitches(p), "pq1.5/10a0.25AYzQ");
}

TEST(FemRemesh, RejectsBadParametersAndMeshes) {
  const TetMesh good = threePhaseBox(2);
  dsc::FemRemeshParameters p;
  p.minDihedralDegrees = 80;
  EXPECT_THROW(dsc::remeshForFem(good, p), dsc::ParameterError);
  p = {};
  p.maxRadiusEdgeRatio = 0.5;
  EXPECT_THROW(dsc::remeshForFem(good, p), dsc::ParameterError);
  TetMesh flipped = good;
  std::swap(flipped.tets[0][2], flipped.tets[0][3]);
  EXPECT_THROW(dsc::remeshForFem(flipped, {}), dsc::ParameterError);
  TetMesh unlabelled = good;
  unlabelled.labels.pop_back();
  EXPECT_THROW(dsc::remeshForFem(unlabelled, {}), dsc::ParameterError);
  EXPECT_THROW(dsc::remeshForFem(TetMesh{}, {}), dsc::ParameterError);
}

}  // namespace
