// Measures against analytic values on a curved configuration: a ball of radius r split by
// the plane x = 0.5 into phases 1 and 2 in a background 0, its interface vertices moved
// onto the sphere, the plane and their circle of intersection by deform(). Volume, the
// sphere and disc areas and the triple line length must match within 2 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "MeshTestUtilities.h"
#include "dsc/mesh/Measures.h"

namespace dsc::test {
namespace {

const Vec3 kCentre(0.5, 0.5, 0.5);
constexpr double kRadius = 0.3;

// Labels of the tetrahedra around v, as a bit set (bit l for label l).
unsigned starLabels(const Complex& c, Vertex v, std::vector<Tet>& star) {
  c.star(v, star);
  unsigned bits = 0;
  for (Tet t : star) bits |= 1u << c.label(t);
  return bits;
}

// Where an interface vertex belongs: the circle for {0,1,2}, the plane for {1,2}, the
// sphere for {0,1} and {0,2}.
Vec3 target(const Vec3& p, unsigned labels) {
  if (labels == 0b111) {
    Vec3 q(0.5, p.y(), p.z());
    const Vec3 d = q - kCentre;
    return kCentre + kRadius * d.normalized();
  }
  if (labels == 0b110) return Vec3(0.5, p.y(), p.z());
  return kCentre + kRadius * (p - kCentre).normalized();
}

TEST(MeshMeasuresAnalytic, SplitBallVolumeAreasAndTripleLine) {
  Complex c = buildLatticeComplex(unitBox(), 1.0 / 30.0, [](const Vec3& p) {
    if ((p - kCentre).norm() >= kRadius) return Label(0);
    return p.x() < 0.5 ? Label(1) : Label(2);
  });
  ASSERT_TRUE(isValid(c));
  std::vector<Tet> star;
  for (int call = 0; call < 6; ++call) {
    Destinations d(c);
    for (Index vi = 0; vi < c.vertexCapacity(); ++vi) {
      const Vertex v(vi);
      if (!c.isAlive(v) || !c.isInterface(v)) continue;
      d.set(v, target(c.position(v), starLabels(c, v, star)));
    }
    deform(c, d);
    ASSERT_TRUE(isValid(c)) << "after deform call " << call;
  }

  const double r = kRadius;
  const double ball = 4.0 / 3.0 * kPi * r * r * r, sphere = 4.0 * kPi * r * r, disc = kPi * r * r,
               circle = 2.0 * kPi * r;
  const auto vol = labelVolumes(c);
  ASSERT_EQ(vol.size(), 3u);
  const double ballVolume = vol[1] + vol[2];
  double sphereArea = 0.0, discArea = 0.0;
  for (const InterfacePatch& p : interfaceAreas(c)) {
    if (p.a == 0) sphereArea += p.area;
    else if (p.a == 1 && p.b == 2) discArea += p.area;
  }
  double tripleLine = 0.0, otherLines = 0.0;
  for (const JunctionLine& j : junctionLengthsByLabels(c))
    (j.labels == std::vector<Label>{0, 1, 2} ? tripleLine : otherLines) += j.length;

  const auto relative = [](double measured, double exact) { return std::abs(measured - exact) / exact; };
  RecordProperty("ball_volume_error", std::to_string(relative(ballVolume, ball)));
  RecordProperty("sphere_area_error", std::to_string(relative(sphereArea, sphere)));
  RecordProperty("disc_area_error", std::to_string(relative(discArea, disc)));
  RecordProperty("triple_line_error", std::to_string(relative(tripleLine, circle)));
  std::printf("relative errors: ball volume %.4f%%, halves %.4f%% %.4f%%, sphere area %.4f%%, disc area %.4f%%, "
              "triple line %.4f%% (other junction lines %.4g)\n",
              100 * relative(ballVolume, ball), 100 * relative(vol[1], ball / 2), 100 * relative(vol[2], ball / 2),
              100 * relative(sphereArea, sphere), 100 * relative(discArea, disc), 100 * relative(tripleLine, circle),
              otherLines);
  EXPECT_LT(relative(ballVolume, ball), 0.02);
  EXPECT_LT(relative(vol[1], ball / 2), 0.02);
  EXPECT_LT(relative(vol[2], ball / 2), 0.02);
  EXPECT_LT(relative(sphereArea, sphere), 0.02);
  EXPECT_LT(relative(discArea, disc), 0.02);
  EXPECT_LT(relative(tripleLine, circle), 0.02);
  EXPECT_LT(otherLines, 0.02 * circle);  // no spurious triple lines
  EXPECT_EQ(componentsPerLabel(c), (std::vector<int>{1, 1, 1}));
}

}  // namespace
}  // namespace dsc::test
