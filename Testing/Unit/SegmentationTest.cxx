// The segmentation model: quadrature, voxel labelling, and accuracy floors on small
// phantoms (intensity and probability models), validity and determinism of the result.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "PaddedCtPhantom.h"
#include "dsc/Error.h"
#include "dsc/image/GaussianBlur.h"
#include "dsc/image/IntensityRescale.h"
#include "dsc/image/PaddingMask.h"
#include "dsc/mesh/Lattice.h"
#include "dsc/mesh/Validator.h"
#include "dsc/phantom/DefaultPhantom.h"
#include "dsc/phantom/GeneratePhantom.h"
#include "dsc/segmentation/ImageField.h"
#include "dsc/segmentation/InitialComplex.h"
#include "dsc/segmentation/MemoryBudget.h"
#include "dsc/segmentation/Segmentation.h"
#include "dsc/segmentation/TriangleQuadrature.h"
#include "dsc/segmentation/VoxelClasses.h"
#include "dsc/segmentation/VoxelLabelling.h"

namespace dsc {
namespace {

double correctFraction(const std::vector<std::uint8_t>& a, const LabelVolume& truth) {
  long ok = 0;
  for (std::size_t v = 0; v < a.size(); ++v) ok += a[v] == truth.voxels[v];
  return static_cast<double>(ok) / static_cast<double>(a.size());
}

// The share of the truth's voxels of `label` that `a` labels so too; -1 without any.
double keptFraction(const std::vector<std::uint8_t>& a, const LabelVolume& truth, std::uint8_t label) {
  long of = 0, kept = 0;
  for (std::size_t v = 0; v < a.size(); ++v) {
    if (truth.voxels[v] != label) continue;
    ++of;
    kept += a[v] == label;
  }
  return of > 0 ? static_cast<double>(kept) / static_cast<double>(of) : -1.0;
}

TEST(TriangleQuadrature, RulesIntegratePolynomialsExactly) {
  // Over the reference triangle, the mean of xi1^a xi2^b is 2 a! b! / (a + b + 2)!.
  auto exact = [](int a, int b) {
    return 2.0 * std::tgamma(a + 1) * std::tgamma(b + 1) / std::tgamma(a + b + 3);
  };
  for (int degree : {1, 2, 4, 5}) {
    const auto& rule = triangleRule(degree);
    double wsum = 0.0;
    for (const auto& q : rule) wsum += q.w;
    EXPECT_NEAR(wsum, 1.0, 1e-12);
    for (int a = 0; a <= degree; ++a)
      for (int b = 0; a + b <= degree; ++b) {
        double s = 0.0;
        for (const auto& q : rule) s += q.w * std::pow(q.xi[1], a) * std::pow(q.xi[2], b);
        EXPECT_NEAR(s, exact(a, b), 1e-9) << "degree " << degree << " monomial " << a << "," << b;
      }
  }
}

TEST(TriangleQuadrature, AreaChoosesMorePointsForLargerTriangles) {
  std::vector<QuadraturePoint> q;
  quadratureForArea(0.5, q);
  EXPECT_EQ(q.size(), 1u);
  q.clear();
  quadratureForArea(100.0, q);
  EXPECT_GT(q.size(), 7u);
  double w = 0.0, x1 = 0.0;
  for (const auto& p : q) {
    w += p.w;
    x1 += p.w * p.xi[1];
  }
  EXPECT_NEAR(w, 1.0, 1e-12);
  EXPECT_NEAR(x1, 1.0 / 3.0, 1e-12);
}

TEST(TriangleQuadrature, AtLeastTheSampleDensityAtEveryArea) {
  std::vector<QuadraturePoint> q;
  for (double area : {0.3, 0.5, 0.9, 1.5, 2.5, 3.0, 4.5, 9.0, 15.0, 20.0, 47.0, 100.0, 1000.0}) {
    q.clear();
    quadratureForArea(area, q);
    EXPECT_GE(static_cast<double>(q.size()), kQuadraturePointsPerVoxelArea * area) << "area " << area;
    double w = 0.0;
    for (const auto& p : q) w += p.w;
    EXPECT_NEAR(w, 1.0, 1e-12) << "area " << area;
  }
}

TEST(TriangleQuadrature, KeptRulesAndRulesMadeInScratchIntegrateExactly) {
  // Up to 896 voxel areas the rule is one kept for the program's life; above it,
  // the scratch holds it. Either way the 7-point rule on each sub-triangle integrates
  // polynomials up to degree 5 exactly, and a kept rule stays right after a large one.
  auto exact = [](int a, int b) {
    return 2.0 * std::tgamma(a + 1) * std::tgamma(b + 1) / std::tgamma(a + b + 3);
  };
  std::vector<QuadraturePoint> scratch;
  for (double area : {0.4, 2.0, 40.0, 890.0, 900.0, 3000.0, 40.0}) {
    const std::vector<QuadraturePoint>& rule = quadratureRuleForArea(area, scratch);
    EXPECT_EQ(&rule == &scratch, area > 896.0) << "area " << area;
    EXPECT_GE(static_cast<double>(rule.size()), kQuadraturePointsPerVoxelArea * area) << "area " << area;
    const int degree = area <= 0.5 ? 1 : area <= 1.5 ? 2 : area <= 3.0 ? 4 : 5;
    for (int a = 0; a <= degree; ++a)
      for (int b = 0; a + b <= degree; ++b) {
        double sum = 0.0;
        for (const auto& q : rule) sum += q.w * std::pow(q.xi[1], a) * std::pow(q.xi[2], b);
        EXPECT_NEAR(sum, exact(a, b), 1e-9) << "area " << area << " monomial " << a << "," << b;
      }
  }
}

TEST(ImageFieldSampling, TrilinearAndClamped) {
  FloatVolume v;
  v.geometry.size = {3, 3, 3};
  v.geometry.spacing = {1.0, 2.0, 0.5};
  v.voxels.resize(27);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) v.at(i, j, k) = static_cast<float>(i + 10 * j + 100 * k);
  const ImageField f(v);
  EXPECT_NEAR(f.sample(Vec3(0.5, 1.0, 0.25)), 0.5 + 5 + 50, 1e-9);  // linear: exact
  EXPECT_NEAR(f.sample(Vec3(-5, -5, -5)), 0.0, 1e-9);              // clamped
  EXPECT_NEAR(f.sample(Vec3(9, 9, 9)), 2 + 20 + 200, 1e-9);
  const Box b = f.box();
  EXPECT_DOUBLE_EQ(b.lo[1], -1.0);
  EXPECT_DOUBLE_EQ(b.hi[2], 1.25);
  const ImageField n(v, ImageField::Interpolation::Nearest);
  EXPECT_EQ(n.sample(Vec3(0.4, 1.2, 0.3)), 0 + 10 * 1 + 100 * 1);  // voxel (0, 1, 1)
  EXPECT_EQ(n.sample(Vec3(1.6, 0.9, 0.2)), 2 + 0 + 0);            // voxel (2, 0, 0)
  EXPECT_EQ(n.sample(Vec3(9, -9, 9)), 2 + 0 + 200);               // clamped
}

TEST(VoxelLabelling, AgreesWithPointLocation) {
  // A deformed three-phase complex over a 13 x 11 x 9 grid with anisotropic spacing.
  const VoxelGrid g{{13, 11, 9}, {1.0, 1.5, 2.0}};
  const Box box{Vec3(-0.5, -0.75, -1.0), Vec3(12.5, 15.75, 17.0)};
  Complex c = buildLatticeComplex(box, 2.3, [](const Vec3& p) {
    if ((p - Vec3(6, 8, 8)).norm() < 4.5) return Label(2);
    return p.x() + 0.3 * p.z() < 7.0 ? Label(1) : Label(0);
  });
  // Jitter interior vertices so that nothing is lattice-aligned.
  for (Index v = 0; v < c.vertexCapacity(); ++v)
    if (!c.isBoxVertex(Vertex(v)))
      c.setPosition(Vertex(v), c.position(Vertex(v)) +
                                   0.3 * Vec3(std::sin(v * 1.3), std::cos(v * 0.7), std::sin(v * 2.1)));
  ASSERT_TRUE(validateComplex(c).ok());
  VoxelLabelling out;
  labelVoxels(c, g, out);
  EXPECT_EQ(out.inconsistentCrossings, 0);
  long mismatches = 0;
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        const Vec3 x(i * g.spacing[0], j * g.spacing[1], k * g.spacing[2]);
        int found = -1;
        for (Index t = 0; t < c.tetCapacity() && found < 0; ++t) {
          const auto& tv = c.tetVertices(Tet(t));
          const Vec3 p[4] = {c.position(Vertex(tv[0])), c.position(Vertex(tv[1])),
                             c.position(Vertex(tv[2])), c.position(Vertex(tv[3]))};
          const double v0 = orient3d(x, p[1], p[2], p[3]), v1 = orient3d(p[0], x, p[2], p[3]),
                       v2 = orient3d(p[0], p[1], x, p[3]), v3 = orient3d(p[0], p[1], p[2], x);
          if (v0 > 1e-9 && v1 > 1e-9 && v2 > 1e-9 && v3 > 1e-9) found = c.label(Tet(t));
        }
        if (found < 0) continue;  // on a face: either side is right
        mismatches += out.labels[i + g.size[0] * (j + g.size[1] * k)] != found;
      }
  EXPECT_EQ(mismatches, 0);
}

TEST(VoxelClasses, AUniformBoxHoldsOnlyThatClassAtEverySample) {
  // An anisotropic image with a smooth ramp and a ball, thresholded at two levels.
  FloatVolume v;
  v.geometry.size = {23, 17, 29};
  v.geometry.spacing = {0.7, 1.3, 1.0};
  const double th[2] = {0.35, 0.7};
  std::vector<std::uint8_t> cls;
  for (int k = 0; k < 29; ++k)
    for (int j = 0; j < 17; ++j)
      for (int i = 0; i < 23; ++i) {
        const Vec3 p(i * 0.7, j * 1.3, k * 1.0);
        const float x = static_cast<float>(0.02 * p.x() + ((p - Vec3(8, 11, 14)).norm() < 6.0 ? 0.6 : 0.0));
        v.voxels.push_back(x);
        cls.push_back(static_cast<std::uint8_t>((x >= th[0]) + (x >= th[1])));
      }
  const VoxelClasses classes(v.geometry.size, v.geometry.spacing, cls);
  const ImageField f(v);
  auto classAt = [&](const Vec3& p) { const double x = f.sample(p); return (x >= th[0]) + (x >= th[1]); };
  std::uint32_t seed = 7;
  auto uniform01 = [&] { seed = seed * 1664525u + 1013904223u; return (seed >> 8) / 16777216.0; };
  int uniformBoxes = 0, mixedBoxes = 0;
  const Box box = f.box();
  for (int trial = 0; trial < 400; ++trial) {
    Vec3 a, b;
    for (int d = 0; d < 3; ++d) {
      a[d] = box.lo[d] + uniform01() * (box.hi[d] - box.lo[d]);
      b[d] = std::min(box.hi[d], a[d] + uniform01() * 6.0);
    }
    const int k = classes.uniformIn(a, b);
    if (k < 0) {
      ++mixedBoxes;
      continue;
    }
    ++uniformBoxes;
    for (int s = 0; s < 50; ++s) {
      const Vec3 p(a.x() + uniform01() * (b.x() - a.x()), a.y() + uniform01() * (b.y() - a.y()),
                   a.z() + uniform01() * (b.z() - a.z()));
      ASSERT_EQ(classAt(p), k) << "a sample in a box reported uniform has another class";
    }
  }
  EXPECT_GT(uniformBoxes, 50);
  EXPECT_GT(mixedBoxes, 50);
  // A box across the ball's surface is mixed; one inside the ball is class 2 or 1.
  EXPECT_EQ(classes.uniformIn(Vec3(1, 10, 13), Vec3(9, 12, 15)), -1);
  EXPECT_EQ(classes.uniformIn(Vec3(0, 0, 27), Vec3(2, 2, 28)), 0);
}

// The first classification of the initial-complex tests: a ball of radius 11 in a box of
// 48 voxels.
const Vec3 kSphereCentre(20, 24, 26);
Box sphereBox() { return Box{Vec3::Constant(-0.5), Vec3::Constant(47.5)}; }
int classAt(const Vec3& p) { return (p - kSphereCentre).norm() < 11.0 ? 1 : 0; }

TEST(InitialComplex, FineNearTheClassBoundaryCoarseElsewhereAndValid) {
  const Box box = sphereBox();
  const Vec3& centre = kSphereCentre;
  InitialMeshParameters ip;
  ip.edgeLength = 3.0;
  ip.coarseLevels = 2;
  InitialMeshStats st;
  const Complex c = buildInitialComplex(box, ip, classAt, {}, &st);
  EXPECT_TRUE(validateComplex(c).ok()) << validateComplex(c).summary();
  EXPECT_GT(st.splits, 0);
  const Complex uniform = buildLatticeComplex(box, 3.0, [](const Vec3&) { return Label(0); });
  EXPECT_LT(c.tetCount(), uniform.tetCount() / 2) << "coarse away from the sphere";
  EXPECT_EQ(c.edgeLength(), 3.0);
  // Every tetrahedron the sphere passes through has its edges refined to about L.
  for (Index t = 0; t < c.tetCapacity(); ++t) {
    const auto& tv = c.tetVertices(Tet(t));
    double dmin = 1e9, dmax = -1e9, longest = 0.0;
    for (int i = 0; i < 4; ++i) {
      const double d = (c.position(Vertex(tv[i])) - centre).norm() - 11.0;
      dmin = std::min(dmin, d);
      dmax = std::max(dmax, d);
      for (int j = 0; j < i; ++j)
        longest = std::max(longest, (c.position(Vertex(tv[i])) - c.position(Vertex(tv[j]))).norm());
    }
    if (dmin < -1.0 && dmax > 1.0) {
      EXPECT_LE(longest, 1.8 * 3.0 + 1e-9) << "tet " << t;
    }
  }
}

// The refinement stops at its tetrahedron bound (and says so); the lattice count is the
// coarse lattice's.
TEST(InitialComplex, RefinementStopsAtItsTetrahedronBound) {
  const Box box = sphereBox();
  InitialMeshParameters ip;
  ip.edgeLength = 1.5;
  ip.coarseLevels = 2;
  InitialMeshStats free, bounded;
  const Complex all = buildInitialComplex(box, ip, classAt, {}, &free);
  EXPECT_FALSE(free.overBudget);
  EXPECT_EQ(static_cast<double>(free.latticeTetrahedra), initialLatticeTetrahedra(box, ip));
  ip.maxTetrahedra = static_cast<std::uint64_t>(free.latticeTetrahedra) + 1000;
  const Complex cut = buildInitialComplex(box, ip, classAt, {}, &bounded);
  EXPECT_TRUE(bounded.overBudget);
  EXPECT_LT(cut.tetCount(), all.tetCount());
  EXPECT_TRUE(validateComplex(cut).ok()) << validateComplex(cut).summary();
}

// The refinement shows signs of life after every round and every aliveSplits
// bisections, and a false from the caller stops it with a valid complex.
TEST(InitialComplex, RefinementCallsAliveAndStopsWhenTold) {
  const Box box = sphereBox();
  InitialMeshParameters ip;
  ip.edgeLength = 1.5;
  ip.coarseLevels = 2;
  ip.aliveSplits = 100;
  long calls = 0;
  ip.alive = [&] { return ++calls > 0; };
  InitialMeshStats all;
  const Complex whole = buildInitialComplex(box, ip, classAt, {}, &all);
  EXPECT_FALSE(all.cancelled);
  ASSERT_GT(all.splits, 4 * ip.aliveSplits);
  EXPECT_EQ(calls, 1 + all.rounds + all.splits / ip.aliveSplits);  // the lattice, then the rounds
  // The lattice (a call, true), the first round, which ends before the 100th bisection
  // (true), then that bisection, within the second round, which says stop.
  long allowed = 3;
  ip.alive = [&] { return --allowed > 0; };
  InitialMeshStats stopped;
  const Complex cut = buildInitialComplex(box, ip, classAt, {}, &stopped);
  EXPECT_TRUE(stopped.cancelled);
  EXPECT_EQ(stopped.rounds, 2);
  EXPECT_EQ(stopped.splits, ip.aliveSplits);
  EXPECT_LT(cut.tetCount(), whole.tetCount());
  EXPECT_TRUE(validateComplex(cut).ok()) << validateComplex(cut).summary();
}

PhantomParameters smallPhantom(int phases, double variance, int n = 48) {
  PhantomParameters p;
  p.size = {n, n, n};
  p.phases = phases;
  p.noiseVariance = variance;
  p.seed = 11;
  return p;
}

TEST(Segmentation, ThreePhasesUnderNoise) {
  const PhantomVolumes ph = generatePhantom(smallPhantom(3, 0.05));
  SegmentationParameters sp;
  sp.phases = 3;
  const SegmentationResult r = segmentIntensity(ph.image, sp);
  EXPECT_GE(correctFraction(r.voxels.labels, ph.labels), 0.985);
  EXPECT_TRUE(validateComplex(r.complex).ok()) << validateComplex(r.complex).summary();
  ASSERT_EQ(r.means.size(), 3u);
  EXPECT_LT(r.means[0], r.means[1]);
  EXPECT_LT(r.means[1], r.means[2]);
  EXPECT_NEAR(r.means[1], 0.5, 0.03);
}

// A memory limit too small for the mesh: refused with the estimate, nothing computed.
TEST(Segmentation, AMeshBeyondTheMemoryLimitIsRefused) {
  const PhantomVolumes ph = generatePhantom(smallPhantom(3, 0.01, 32));
  SegmentationParameters sp;
  sp.edgeLength = 1.0;
  auto refusedWith = [&](double limitMB, const std::string& words) {
    sp.memoryLimitMB = limitMB;
    try {
      segmentIntensity(ph.image, sp);
      ADD_FAILURE() << "no error under " << limitMB << " MB";
    } catch (const ParameterError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  refusedWith(101.0, "the initial lattice would need about");  // the start fits, the lattice does not
  refusedWith(105.0, "its refinement stopped at");  // the lattice fits, its refinement does not
  // Under a limit that holds it, the run reports its estimate, which the limit bounds.
  sp.edgeLength = 0.0;
  sp.memoryLimitMB = 300.0;
  const SegmentationResult r = segmentIntensity(ph.image, sp);
  EXPECT_GE(r.stats.memoryEstimateMB, MemoryBudget::kFixedBytes / 1e6);
  EXPECT_LE(r.stats.memoryEstimateMB, 300.0);
  // The start's voxels alone, then the mesh, whose stage with the least room (the
  // iterations: fewer bytes per voxel than the initial mesh, more per tetrahedron) bounds it.
  MemoryBudget b;
  b.limitBytes = 200'000'000;
  b.voxels = 1'000'000;
  EXPECT_NO_THROW(b.require(MemoryStage::Start, 0.0, 0.0, "the start"));
  const double fixedAndVoxels = MemoryBudget::kFixedBytes + b.iterations.bytesPerVoxel * 1e6;
  const auto most = static_cast<std::uint64_t>((200e6 - fixedAndVoxels) / b.iterations.bytesPerTetrahedron);
  EXPECT_EQ(b.maxTetrahedra(), most);
  EXPECT_NO_THROW(b.require(MemoryStage::InitialMesh, static_cast<double>(most), 1.0, "the initial mesh"));
  EXPECT_NO_THROW(b.require(MemoryStage::Iterations, static_cast<double>(most), 1.0, "the mesh"));
  EXPECT_THROW(b.require(MemoryStage::Iterations, static_cast<double>(most) * 1.01, 1.0, "the mesh"), ParameterError);
  b.voxels = 6'000'000;  // the smoothed copies of this image alone are too much
  EXPECT_THROW(b.require(MemoryStage::Start, 0.0, 0.0, "the start"), ParameterError);
}

TEST(Segmentation, FivePhases) {
  const PhantomVolumes ph = generatePhantom(smallPhantom(5, 0.02, 64));
  SegmentationParameters sp;
  sp.phases = 5;
  const SegmentationResult r = segmentIntensity(ph.image, sp);
  EXPECT_GE(correctFraction(r.voxels.labels, ph.labels), 0.98);
  EXPECT_TRUE(validateComplex(r.complex).ok());
}

// The electrode phantom (pores, particles and a network one to three voxels thick) of
// size^3 voxels, blurred by `blur` voxels, with noise of that variance.
PhantomVolumes electrodePhantom(int size, double blur, double variance) {
  PhantomParameters pp;
  pp.layout = PhantomLayout::Electrode;
  pp.size = {size, size, size};
  pp.blurSigma = blur;
  pp.noiseVariance = variance;
  return generatePhantom(pp);
}

// Three phases, the run stopped at its initial mesh as it is: no iteration, fairing or
// quality pass.
SegmentationParameters initialMeshOnly(double edgeLength) {
  SegmentationParameters sp;
  sp.phases = 3;
  sp.edgeLength = edgeLength;
  sp.maxIterations = 0;
  sp.interfaceFairing = false;
  sp.finalQualityPass = false;
  return sp;
}

// Never a phase lost in silence: on the electrode phantom (a network one to three voxels
// thick, 1.7 noise sigmas from the particles) the run at the defaults either keeps the
// network or says, with the evidence, that a phase went.
TEST(Segmentation, AThinPhaseIsKeptOrItsLossReported) {
  const PhantomVolumes ph = electrodePhantom(64, 0.4, 0.03);
  SegmentationParameters sp;
  sp.phases = 3;
  const SegmentationResult r = segmentIntensity(ph.image, sp);
  const double correct = correctFraction(r.voxels.labels, ph.labels);
  EXPECT_TRUE(correct >= 0.9 || !r.stats.warnings.empty()) << correct;
  EXPECT_TRUE(validateComplex(r.complex).ok());
}

// Layers of a middle phase 1, 2, 3 and 1.5 voxels thick, tilted against the grid, at low
// noise (the layers phantom, 48^3): the thin-layer refinement keeps at least 95 % of the
// layers' voxels (the default edge, 2 voxels for this sharp image, about 90 %), and the
// run reports how many voxels it refined around.
TEST(Segmentation, TheThinLayerRefinementKeepsLayersOneToThreeVoxelsThick) {
  PhantomParameters pp;
  pp.layout = PhantomLayout::Layers;
  pp.size = {48, 48, 48};
  pp.noiseVariance = 0.01;
  const PhantomVolumes ph = generatePhantom(pp);
  SegmentationParameters sp;
  sp.phases = 3;
  sp.refineThinLayers = true;
  const SegmentationResult r = segmentIntensity(ph.image, sp);
  EXPECT_TRUE(validateComplex(r.complex).ok());
  EXPECT_GE(keptFraction(r.voxels.labels, ph.labels, 1), 0.95);
  EXPECT_GE(correctFraction(r.voxels.labels, ph.labels), 0.992);
  EXPECT_GT(r.stats.thinLayerVoxels, 0);
  sp.refineThinLayers = false;
  sp.maxIterations = 0;  // the count is the set-up's
  EXPECT_EQ(segmentIntensity(ph.image, sp).stats.thinLayerVoxels, 0);
}

// The initial mesh holds the first classification: a network one to three voxels thick
// between the pores and the particles (the electrode phantom without noise or blur, so
// the classification is the truth) keeps its class before any iteration. Reading the
// image between voxel centres would give the pore-network transitions the particles'
// intermediate grey.
TEST(Segmentation, TheInitialMeshHoldsTheVoxelClassification) {
  const PhantomVolumes ph = electrodePhantom(48, 0.0, 0.0);
  const SegmentationResult r = segmentIntensity(ph.image, initialMeshOnly(1.0));
  EXPECT_TRUE(validateComplex(r.complex).ok());
  EXPECT_GE(correctFraction(r.voxels.labels, ph.labels), 0.97);
  EXPECT_GE(keptFraction(r.voxels.labels, ph.labels, 2), 0.9);
}

// With the scanner's blur in the model the first classification's ramps are re-decided on
// the unsmoothed image (RampBands.h): on the blurred electrode the pore-network edges'
// band of particle grey goes in part, and the initial mesh holds more right voxels than
// the thresholds alone give it.
TEST(Segmentation, WithTheBlurTheStartsRampsAreRedecided) {
  const PhantomVolumes ph = electrodePhantom(48, 0.4, 0.03);
  SegmentationParameters sp = initialMeshOnly(1.5);
  sp.alpha = 0.03;
  const SegmentationResult plain = segmentIntensity(ph.image, sp);
  sp.blurSigma = 0.4;
  const SegmentationResult blurred = segmentIntensity(ph.image, sp);
  EXPECT_EQ(plain.stats.rampBandVoxels, 0);
  EXPECT_GT(blurred.stats.rampBandVoxels, 0);
  const double before = correctFraction(plain.voxels.labels, ph.labels);
  const double after = correctFraction(blurred.voxels.labels, ph.labels);
  std::printf("initial mesh: %.4f without the ramps re-decided, %.4f with; %ld voxels changed\n", before, after,
              blurred.stats.rampBandVoxels);
  EXPECT_GE(after, before + 0.0015);  // 0.5782 and 0.5802 measured (at 128^3: 0.7806 and 0.8043)
  EXPECT_TRUE(validateComplex(blurred.complex).ok());
}

// The scanner's blur in the model: a bright slab two voxels thick, dimmed by a blur of
// 0.7 voxel, comes out at its own intensity when the run knows the blur, and at the
// dimmed one without; both keep its thickness, and the meshes stay valid.
TEST(Segmentation, TheBlurModelGivesAThinBlurredSlabItsOwnMean) {
  FloatVolume image;
  image.geometry.size = {32, 32, 32};
  image.voxels.assign(32 * 32 * 32, 0.3f);
  for (std::size_t v = 0; v < image.voxels.size(); ++v) {
    const std::size_t k = v / (32 * 32);
    if (k == 14 || k == 15) image.voxels[v] = 0.8f;
  }
  image = gaussianBlur(image, 0.7);
  std::mt19937 rng(3);
  std::normal_distribution<float> noise(0.0f, 0.05f);
  for (float& x : image.voxels) x += noise(rng);
  SegmentationParameters sp;
  sp.phases = 2;
  auto slabVoxels = [](const SegmentationResult& r) {
    long n = 0;
    for (const std::uint8_t l : r.voxels.labels) n += l == 1;
    return static_cast<double>(n) / (32 * 32);  // in voxel layers
  };
  const SegmentationResult plain = segmentIntensity(image, sp);
  sp.blurSigma = 0.7;
  const SegmentationResult blurred = segmentIntensity(image, sp);
  EXPECT_NEAR(blurred.means[1], 0.8, 0.03);
  EXPECT_NEAR(blurred.means[0], 0.3, 0.02);
  EXPECT_LT(plain.means[1], 0.72);  // the blur's dimming, which the model then takes for the phase
  EXPECT_NEAR(slabVoxels(blurred), 2.0, 0.2);
  EXPECT_NEAR(slabVoxels(plain), 2.0, 0.2);
  EXPECT_TRUE(validateComplex(blurred.complex).ok());
  EXPECT_TRUE(validateComplex(plain.complex).ok());
}

// A blur the model cannot take: negative, or wider than 64 voxel lengths (a blur of that
// width at every iteration), and with probability maps.
TEST(Segmentation, AnAbsurdBlurIsRefused) {
  FloatVolume v;
  v.geometry.size = {8, 8, 8};
  v.geometry.spacing = {0.5, 0.5, 0.5};
  v.voxels.assign(512, 0.0f);
  for (std::size_t i = 0; i < 256; ++i) v.voxels[i] = 1.0f;
  SegmentationParameters sp;
  sp.phases = 2;
  sp.blurSigma = -0.1;
  EXPECT_THROW(segmentIntensity(v, sp), ParameterError);
  sp.blurSigma = 33.0;  // 66 voxel lengths
  try {
    segmentIntensity(v, sp);
    ADD_FAILURE() << "accepted";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("at most 64 voxel lengths (32 mm"), std::string::npos) << e.what();
  }
  sp.blurSigma = 0.5;
  FloatVolume other = v;
  for (float& x : other.voxels) x = 1.0f - x;
  EXPECT_THROW(segmentProbabilities({v, other}, sp), ParameterError);
}

// The sub-voxel figure in small: on a partial-volume phantom under strong noise the
// interface fairing brings the interface vertices closer to the analytic surfaces
// (mean of the nearer phase's |signed distance|) and moves the voxel labels by little
// either way (Benchmarks.md, "Sub-voxel interfaces"); the complex stays valid.
TEST(Segmentation, InterfaceFairingBringsVerticesCloserToTheTrueSurfaces) {
  PhantomParameters pp = smallPhantom(3, 0.1, 64);
  pp.supersampling = 4;
  const PhantomVolumes ph = generatePhantom(pp);
  const Phantom phantom = makeDefaultPhantom(pp);
  auto meanDistance = [&](const Complex& c) {
    double sum = 0.0;
    long n = 0;
    std::vector<Tet> star;
    for (Index vi = 0; vi < c.vertexCapacity(); ++vi) {
      const Vertex v(vi);
      if (!c.isAlive(v) || !c.isInterface(v)) continue;
      c.star(v, star);
      unsigned labels = 0;
      for (Tet t : star) labels |= 1u << c.label(t);
      const Vec3& p = c.position(v);  // engine frame = physical here (origin 0, identity)
      double d = INFINITY;
      for (int k = 0; k < 3; ++k)
        if (labels & (1u << k)) d = std::min(d, std::abs(phantom.signedDistance({p.x(), p.y(), p.z()}, k)));
      sum += d;
      ++n;
    }
    return sum / static_cast<double>(n);
  };
  SegmentationParameters sp;
  sp.startSmoothing = StartSmoothing::Gaussian;  // the start the fairing's figures were measured from
  sp.interfaceFairing = false;
  const SegmentationResult raw = segmentIntensity(ph.image, sp);
  sp.interfaceFairing = true;
  const SegmentationResult faired = segmentIntensity(ph.image, sp);
  ASSERT_TRUE(validateComplex(faired.complex).ok()) << validateComplex(faired.complex).summary();
  EXPECT_GT(faired.stats.fairing.movedVertices, 0);
  const double before = meanDistance(raw.complex), after = meanDistance(faired.complex);
  EXPECT_LT(after, 0.92 * before) << "without fairing " << before << " mm, with " << after << " mm";
  EXPECT_NEAR(correctFraction(faired.voxels.labels, ph.labels), correctFraction(raw.voxels.labels, ph.labels), 1e-3);
}

// Sampling and edge length from the image: a sharp image of low noise gets the
// nearest voxel's value and 2-voxel edges; partial volume or strong noise trilinear
// sampling and 3 voxels; what the caller sets stays.
TEST(Segmentation, SamplingAndEdgeLengthFollowTheImage) {
  auto run = [](const PhantomParameters& pp, SegmentationParameters sp) {
    const PhantomVolumes ph = generatePhantom(pp);
    SegmentationResult r = segmentIntensity(ph.image, sp);
    EXPECT_TRUE(validateComplex(r.complex).ok()) << validateComplex(r.complex).summary();
    EXPECT_GE(correctFraction(r.voxels.labels, ph.labels), 0.98);
    return r.stats;
  };
  const PhantomParameters sharp = smallPhantom(3, 0.01);
  PhantomParameters partial = sharp;
  partial.supersampling = 4;
  const SegmentationParameters defaults;
  const SegmentationStats s = run(sharp, defaults);
  EXPECT_TRUE(s.nearestSampling);
  EXPECT_LT(s.imageModel.mixedness, kSharpMixedness);
  EXPECT_DOUBLE_EQ(s.edgeLength, 2.0);
  const SegmentationStats pv = run(partial, defaults);
  EXPECT_FALSE(pv.nearestSampling);
  EXPECT_GT(pv.imageModel.mixedness, kSharpMixedness);
  EXPECT_DOUBLE_EQ(pv.edgeLength, 3.0);
  const SegmentationStats noisy = run(smallPhantom(3, 0.1), defaults);
  EXPECT_FALSE(noisy.nearestSampling);
  EXPECT_DOUBLE_EQ(noisy.edgeLength, 3.0);
  SegmentationParameters forced;
  forced.sampling = Sampling::Linear;
  forced.edgeLength = 2.5;
  const SegmentationStats f = run(sharp, forced);
  EXPECT_FALSE(f.nearestSampling);
  EXPECT_DOUBLE_EQ(f.edgeLength, 2.5);
  forced.sampling = Sampling::Nearest;
  EXPECT_TRUE(run(partial, forced).nearestSampling);
}

TEST(Segmentation, DefaultEdgeLengthRule) {
  ImageGeometry g;
  g.size = {100, 100, 100};
  ImageModelEstimate m;
  m.noiseSigma = 0.1;
  m.minContrast = 0.5;
  m.mixedness = 0.0;
  EXPECT_DOUBLE_EQ(defaultEdgeLength(m, g), 2.0);  // sharp, sigma / c = 0.2
  m.noiseSigma = 0.25;
  EXPECT_DOUBLE_EQ(defaultEdgeLength(m, g), 3.0);  // sigma / c = 0.5 > 0.44
  m.noiseSigma = 0.1;
  m.mixedness = 0.5;
  EXPECT_DOUBLE_EQ(defaultEdgeLength(m, g), 3.0);  // partial volume
  m.mixedness = std::nan("");
  EXPECT_DOUBLE_EQ(defaultEdgeLength(m, g), 3.0);  // not measured
  m.mixedness = 0.0;
  m.minContrast = 0.0;
  EXPECT_DOUBLE_EQ(defaultEdgeLength(m, g), 3.0);  // one phase
  m.minContrast = 0.5;
  g.spacing = {0.5, 0.5, 2.0};
  EXPECT_NEAR(defaultEdgeLength(m, g), 2.0 * std::cbrt(0.5), 1e-12);
  g.spacing = {1.0, 1.0, 1.0};
  g.size = {700, 700, 700};  // 2 voxels: 2.6e8 initial tetrahedra, over the budget
  EXPECT_DOUBLE_EQ(defaultEdgeLength(m, g), 3.0);
}

TEST(Segmentation, ProbabilityMaps) {
  // Soft maps from the ground truth, blurred across the interfaces and noisy.
  PhantomParameters pp = smallPhantom(3, 0.0);
  const PhantomVolumes ph = generatePhantom(pp);
  std::vector<FloatVolume> maps(3, ph.image);
  std::uint64_t state = 42;
  auto uniform = [&]() {  // a small deterministic generator, portable across libraries
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (std::size_t v = 0; v < ph.image.voxels.size(); ++v) {
    double p[3];
    double sum = 0.0;
    for (int k = 0; k < 3; ++k) sum += p[k] = (ph.labels.voxels[v] == k ? 0.6 : 0.2) + 0.3 * uniform();
    for (int k = 0; k < 3; ++k) maps[k].voxels[v] = static_cast<float>(p[k] / sum);
  }
  SegmentationParameters sp;
  const SegmentationResult r = segmentProbabilities(maps, sp);
  EXPECT_GE(correctFraction(r.voxels.labels, ph.labels), 0.985);
  EXPECT_TRUE(validateComplex(r.complex).ok());
}

TEST(Segmentation, AnisotropicSpacingKeepsTheGrid) {
  PhantomParameters pp = smallPhantom(3, 0.01, 40);
  pp.spacing = {0.8, 0.8, 1.6};
  const PhantomVolumes ph = generatePhantom(pp);
  SegmentationParameters sp;
  const SegmentationResult r = segmentIntensity(ph.image, sp);
  ASSERT_EQ(r.voxels.labels.size(), ph.labels.voxels.size());
  EXPECT_GE(correctFraction(r.voxels.labels, ph.labels), 0.98);
  const Box b = r.complex.box();
  EXPECT_NEAR(b.hi[2] - b.lo[2], 40 * 1.6, 1e-9);
}

// The same mesh, bit for bit: positions, tetrahedra, labels and the voxel labels.
void expectIdentical(const SegmentationResult& a, const SegmentationResult& b, const std::string& what) {
  ASSERT_EQ(a.complex.tetCount(), b.complex.tetCount()) << what;
  ASSERT_EQ(a.complex.vertexCount(), b.complex.vertexCount()) << what;
  for (Index v = 0; v < a.complex.vertexCapacity(); ++v)
    ASSERT_EQ(a.complex.position(Vertex(v)), b.complex.position(Vertex(v))) << what << ", vertex " << v;
  for (Index t = 0; t < a.complex.tetCapacity(); ++t) {
    ASSERT_EQ(a.complex.tetVertices(Tet(t)), b.complex.tetVertices(Tet(t))) << what << ", tetrahedron " << t;
    ASSERT_EQ(a.complex.label(Tet(t)), b.complex.label(Tet(t))) << what << ", tetrahedron " << t;
  }
  EXPECT_EQ(a.voxels.labels, b.voxels.labels) << what;
  EXPECT_EQ(a.means, b.means) << what;
  EXPECT_EQ(a.stats.iterations, b.stats.iterations) << what;
}

TEST(Segmentation, DeterministicForTheSameInput) {
  const PhantomVolumes ph = generatePhantom(smallPhantom(3, 0.05, 32));
  SegmentationParameters sp;
  const SegmentationResult a = segmentIntensity(ph.image, sp);
  const SegmentationResult b = segmentIntensity(ph.image, sp);
  expectIdentical(a, b, "two runs");
}

TEST(Segmentation, IdenticalForAnyThreadCount) {
  // Both models, at an edge where the mesh work is spread over several spatial blocks.
  const PhantomVolumes ph = generatePhantom(smallPhantom(3, 0.05, 40));
  SegmentationParameters sp;
  sp.threads = 1;
  const SegmentationResult one = segmentIntensity(ph.image, sp);
  EXPECT_TRUE(validateComplex(one.complex).ok());
  for (int threads : {2, 4}) {
    sp.threads = threads;
    expectIdentical(one, segmentIntensity(ph.image, sp), std::to_string(threads) + " threads, intensities");
  }
  SegmentationParameters blurred = sp;  // the blur model's rewritten image too
  blurred.blurSigma = 0.6;
  blurred.threads = 1;
  const SegmentationResult blurOne = segmentIntensity(ph.image, blurred);
  EXPECT_GT(blurOne.stats.rampBandVoxels, 0);  // and its ramps re-decided
  blurred.threads = 4;
  expectIdentical(blurOne, segmentIntensity(ph.image, blurred), "4 threads, intensities with a blur");
  PhantomParameters layers;  // the thin-layer refinement, its kept vertices and finer steps
  layers.layout = PhantomLayout::Layers;
  layers.size = {40, 40, 40};
  layers.noiseVariance = 0.01;
  const PhantomVolumes lp = generatePhantom(layers);
  SegmentationParameters thin;
  thin.refineThinLayers = true;
  thin.threads = 1;
  const SegmentationResult thinOne = segmentIntensity(lp.image, thin);
  EXPECT_GT(thinOne.stats.thinLayerVoxels, 0);
  thin.threads = 4;
  expectIdentical(thinOne, segmentIntensity(lp.image, thin), "4 threads, thin-layer refinement");
  std::vector<FloatVolume> maps(3, ph.image);
  for (int k = 0; k < 3; ++k)
    for (std::size_t v = 0; v < ph.labels.voxels.size(); ++v)
      maps[k].voxels[v] = ph.labels.voxels[v] == k ? 0.8f : 0.1f;
  sp.threads = 1;
  const SegmentationResult pOne = segmentProbabilities(maps, sp);
  for (int threads : {2, 4}) {
    sp.threads = threads;
    expectIdentical(pOne, segmentProbabilities(maps, sp), std::to_string(threads) + " threads, probabilities");
  }
  // Maps handed over give the same mesh as maps lent, and are taken.
  std::vector<FloatVolume> given = maps;
  expectIdentical(pOne, segmentProbabilities(std::move(given), sp), "maps handed over");
  EXPECT_TRUE(given.empty());
  sp.threads = -1;
  EXPECT_THROW(segmentIntensity(ph.image, sp), ParameterError);
}

// A given first labelling replaces the thresholds: the truth with its labels permuted
// gives the truth back, ordered by mean, the same on any thread count; bad starts are
// refused with what is wrong.
TEST(Segmentation, StartsFromAGivenLabelling) {
  const PhantomVolumes ph = generatePhantom(smallPhantom(3, 0.05, 32));
  std::vector<std::uint8_t> start = ph.labels.voxels;
  for (std::uint8_t& l : start) l = static_cast<std::uint8_t>((l + 1) % 3);  // not in mean order
  SegmentationParameters sp;
  sp.phases = kAutoPhases;
  sp.threads = 1;
  const SegmentationResult r = segmentIntensityFromLabels(FloatVolume(ph.image), start, {}, sp);
  EXPECT_TRUE(validateComplex(r.complex).ok()) << validateComplex(r.complex).summary();
  EXPECT_EQ(r.stats.phases, 3);
  EXPECT_GE(correctFraction(r.voxels.labels, ph.labels), 0.985);
  ASSERT_EQ(r.means.size(), 3u);
  EXPECT_LT(r.means[0], r.means[1]);
  EXPECT_LT(r.means[1], r.means[2]);
  sp.threads = 2;
  expectIdentical(r, segmentIntensityFromLabels(FloatVolume(ph.image), start, {}, sp), "2 threads, from labels");
  sp.phases = 3;
  EXPECT_NO_THROW(segmentIntensityFromLabels(FloatVolume(ph.image), start, {}, sp));

  const auto refusal = [&](std::vector<std::uint8_t> labels, int phases) -> std::string {
    SegmentationParameters q;
    q.phases = phases;
    try {
      segmentIntensityFromLabels(FloatVolume(ph.image), std::move(labels), {}, q);
    } catch (const ParameterError& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_NE(refusal(std::vector<std::uint8_t>(start.begin(), start.end() - 1), 3).find("voxels, the image"),
            std::string::npos);
  EXPECT_NE(refusal(start, 4).find("3 labels, not the 4 phases"), std::string::npos);
  std::vector<std::uint8_t> gap = start;
  for (std::uint8_t& l : gap) l = l == 1 ? 2 : l;
  EXPECT_NE(refusal(gap, kAutoPhases).find("label 2 but no voxel of label 1"), std::string::npos);
  EXPECT_NE(refusal(std::vector<std::uint8_t>(start.size(), 0), kAutoPhases).find("one label only"),
            std::string::npos);
  std::vector<std::uint8_t> high = start;
  high[0] = 255;
  EXPECT_NE(refusal(high, kAutoPhases).find("label 255"), std::string::npos);
  SegmentationParameters otsu;
  otsu.phases = 3;
  otsu.initialisation = Initialisation::Otsu;
  EXPECT_THROW(segmentIntensityFromLabels(FloatVolume(ph.image), start, {}, otsu), ParameterError);

  // Labels 1..N without a 0 (segments covering the image, as Slicer exports them) are
  // 0..N-1 shifted: the same run.
  std::vector<std::uint8_t> fromOne = start;
  for (std::uint8_t& l : fromOne) ++l;
  sp.threads = 1;
  expectIdentical(r, segmentIntensityFromLabels(FloatVolume(ph.image), fromOne, {}, sp), "labels 1..3");
  // A label only on voxels outside the model has no data to give it a mean.
  std::vector<std::uint8_t> outside(start.size(), 0);
  for (std::size_t v = 0; v < start.size(); ++v) outside[v] = start[v] == 2;
  try {
    segmentIntensityFromLabels(FloatVolume(ph.image), start, outside, sp);
    ADD_FAILURE() << "a label only outside the model was taken";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("label 2 only on voxels outside the model"), std::string::npos) << e.what();
  }
}

TEST(Segmentation, FrozenVerticesKeepTheAccuracyAndSaveMoves) {
  // The active set leaves vertices at their noise floor where they are: fewer moves in
  // all, the same accuracy on average over four noise seeds, within 13 voxels of 40^3
  // (single runs differ by tens of voxels either way, as with any change of the order
  // of the moves).
  long movesAll = 0, movesActive = 0;
  auto counter = [](long& moves) {
    return [&moves](double, const IterationReport& r) {
      moves += r.activeVertices;
      return true;
    };
  };
  double correctAll = 0.0, correctActive = 0.0;
  for (const std::uint64_t seed : {11, 1, 2, 3}) {
    PhantomParameters pp = smallPhantom(3, 0.05, 40);
    pp.seed = seed;
    const PhantomVolumes ph = generatePhantom(pp);
    SegmentationParameters sp;
    sp.freezeDisplacement = 0.0;
    correctAll += correctFraction(segmentIntensity(ph.image, sp, counter(movesAll)).voxels.labels, ph.labels) / 4;
    sp.freezeDisplacement = 0.05;
    const SegmentationResult active = segmentIntensity(ph.image, sp, counter(movesActive));
    EXPECT_TRUE(validateComplex(active.complex).ok());
    correctActive += correctFraction(active.voxels.labels, ph.labels) / 4;
  }
  EXPECT_LT(movesActive, movesAll * 9 / 10);
  EXPECT_NEAR(correctActive, correctAll, 2e-4);
  SegmentationParameters bad;
  bad.freezeDisplacement = -0.1;
  EXPECT_THROW(segmentIntensity(generatePhantom(smallPhantom(3, 0.05, 16)).image, bad), ParameterError);
}

TEST(Segmentation, RejectsBadParametersAndInput) {
  const PhantomVolumes ph = generatePhantom(smallPhantom(3, 0.0, 16));
  SegmentationParameters sp;
  sp.phases = 1;
  EXPECT_THROW(segmentIntensity(ph.image, sp), ParameterError);
  sp.phases = 3;
  sp.alpha = -1.0;
  EXPECT_THROW(segmentIntensity(ph.image, sp), ParameterError);
  sp.alpha = 0.1;
  sp.edgeLength = 1e-4;
  EXPECT_THROW(segmentIntensity(ph.image, sp), ParameterError);
  sp.edgeLength = 0.0;
  FloatVolume bad = ph.image;
  bad.voxels[5] = std::nanf("");
  EXPECT_THROW(segmentIntensity(bad, sp), InputError);
  // Aborting through the progress callback stops at once: at the first report, which
  // comes at the end of the set-up, before any iteration.
  const SegmentationResult r =
      segmentIntensity(ph.image, sp, [](double, const IterationReport&) { return false; });
  EXPECT_TRUE(r.stats.aborted);
  EXPECT_EQ(r.stats.iterations, 0);
  // And at the first report after the first iteration.
  const SegmentationResult later =
      segmentIntensity(ph.image, sp, [&](double, const IterationReport& it) { return it.iteration < 1; });
  EXPECT_TRUE(later.stats.aborted);
  EXPECT_EQ(later.stats.iterations, 1);
}

// The padding around a CT's reconstruction circle is found and masked out of the model:
// the three phases are air, body and bone, and the air's mean is the air's.
TEST(Segmentation, MaskedPaddingIsNotAPhase) {
  const test::PaddedCt ct = test::paddedCtPhantom();
  const PaddingMask padding = detectPadding(ct.hu);
  ASSERT_TRUE(padding.found);
  EXPECT_EQ(padding.value, -1500.0);
  EXPECT_EQ(padding.padded, ct.padded);
  RescaleSettings minmax;
  const IntensityWindow window = rescaleWindow(withPaddingRaised(ct.hu, padding), minmax);
  const FloatVolume rescaled = applyWindow(ct.hu, window);

  SegmentationParameters sp;
  const SegmentationResult masked = segmentIntensity(FloatVolume(rescaled), ct.padded, sp);
  ASSERT_TRUE(validateComplex(masked.complex).ok()) << validateComplex(masked.complex).summary();
  EXPECT_EQ(masked.stats.excludedVoxels, padding.voxels);
  long right = 0, inCircle = 0;
  for (std::size_t v = 0; v < ct.padded.size(); ++v) {
    if (ct.padded[v]) continue;
    ++inCircle;
    right += masked.voxels.labels[v] == ct.truth.voxels[v];
  }
  EXPECT_GT(static_cast<double>(right) / inCircle, 0.98);
  EXPECT_TRUE(masked.stats.warnings.empty());
  // The air's mean is over the air inside the circle alone (the padding, filled with the
  // lowest value inside, would pull it down by about 0.01).
  double air = 0.0, airVoxels = 0.0;
  for (std::size_t v = 0; v < ct.padded.size(); ++v)
    if (!ct.padded[v] && ct.truth.voxels[v] == 0) {
      air += rescaled.voxels[v];
      airVoxels += 1.0;
    }
  EXPECT_NEAR(masked.means[0], air / airVoxels, 0.003);
}

TEST(Segmentation, AMaskOfTheWrongSizeOrCoveringEverythingIsRefused) {
  PhantomParameters pp;
  pp.size = {16, 16, 16};
  const PhantomVolumes ph = generatePhantom(pp);
  EXPECT_THROW(segmentIntensity(FloatVolume(ph.image), std::vector<std::uint8_t>(10, 0), SegmentationParameters{}),
               ParameterError);
  EXPECT_THROW(segmentIntensity(FloatVolume(ph.image), std::vector<std::uint8_t>(ph.image.voxels.size(), 1),
                                SegmentationParameters{}),
               InputError);
}

}  // namespace
}  // namespace dsc
