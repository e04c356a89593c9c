#include "dsc/segmentation/Segmentation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>

#include "dsc/Error.h"
#include "dsc/Parallel.h"
#include "dsc/image/EdgePreservingDiffusion.h"
#include "dsc/image/GaussianBlur.h"
#include "dsc/image/MixtureThresholds.h"
#include "dsc/image/OtsuThresholds.h"
#include "dsc/image/SeparableFilter.h"
#include "dsc/image/ThresholdClasses.h"
#include "dsc/segmentation/InitialComplex.h"
#include "dsc/segmentation/MemoryBudget.h"
#include "dsc/segmentation/ParameterRanges.h"
#include "dsc/segmentation/DataTerm.h"
#include "dsc/segmentation/InterfaceForces.h"
#include "dsc/segmentation/PhaseWarnings.h"
#include "dsc/segmentation/Relabelling.h"
#include "dsc/segmentation/RampBands.h"
#include "dsc/segmentation/ThinLayers.h"
#include "dsc/segmentation/VoxelClasses.h"

namespace dsc {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void validateParameters(const SegmentationParameters& p, const ImageGeometry& g) {
  const auto require = [](const ParameterRange& r, double v, const char* note) {
    if (!inRange(r, v)) {
      std::ostringstream msg;
      msg << r.name << " must be in " << rangeText(r) << note << ", got " << v;
      throw ParameterError(msg.str());
    }
  };
  if (p.phases != kAutoPhases) require(ranges::phases, p.phases, " (or automatic for intensities)");
  if (p.phases == kAutoPhases) require(ranges::autoMaxPhases, p.autoMaxPhases, "");
  require(ranges::alpha, p.alpha, "");
  require(ranges::blurSigma, p.blurSigma, " (0 = none)");
  require(ranges::edgeLength, p.edgeLength, " (0 = from the image)");
  require(ranges::maxIterations, p.maxIterations, "");
  require(ranges::relabelInterval, p.relabelInterval, " (0 = never)");
  require(ranges::timeStep, p.timeStep, "");
  require(ranges::freezeDisplacement, p.freezeDisplacement, "");
  if (p.interfaceFairing) checkFairingParameters(p.fairing);
  checkDiffusionParameters(p.startDiffusion);
  resolveThreads(p.threads);  // throws for a negative or absurd count
  for (int a = 0; a < 3; ++a)
    if (g.size[a] < 2) throw InputError("the image must have at least 2 voxels along each axis");
  // Spacings from a nanometre to a kilometre, and voxels at most 100 times longer along
  // one axis than along another: beyond, the lattice and its tolerances break down
  // (resample such volumes first).
  const double smallest = std::min({g.spacing[0], g.spacing[1], g.spacing[2]});
  const double largest = std::max({g.spacing[0], g.spacing[1], g.spacing[2]});
  if (!(smallest >= 1e-6 && largest <= 1e6))
    throw InputError("voxel spacing must lie in [1e-6, 1e6] mm along every axis");
  if (p.blurSigma > widestGaussianScaleMm(g.spacing)) {  // a blur per iteration of that width
    std::ostringstream msg;
    msg << "blur sigma must be at most " << kMaxGaussianScaleVoxels << " voxel lengths ("
        << widestGaussianScaleMm(g.spacing) << " mm for this image), got " << p.blurSigma;
    throw ParameterError(msg.str());
  }
  // The mesh is built in physical coordinates: an origin so far out that a voxel is
  // below its rounding error would leave no orientation to compute.
  for (int a = 0; a < 3; ++a)
    if (!(std::abs(g.origin[a]) <= 1e9 && std::abs(g.origin[a]) <= 1e9 * smallest)) {
      std::ostringstream msg;
      msg << "the origin (" << g.origin[0] << ", " << g.origin[1] << ", " << g.origin[2]
          << " mm) lies too far out for the voxel size; it must be within 1e9 mm and 1e9 voxels of zero";
      throw InputError(msg.str());
    }
  if (largest > 100.0 * smallest)
    throw InputError("voxels more than 100 times longer along one axis than another (spacing " +
                     std::to_string(g.spacing[0]) + ", " + std::to_string(g.spacing[1]) + ", " +
                     std::to_string(g.spacing[2]) + " mm); resample the volume first");
}

// Whether a lattice of edge L over a box of this volume stays below ~2e8 tetrahedra (6
// per cube).
bool withinLatticeBudget(double boxVolume, double L) { return boxVolume / (L * L * L) * 6.0 <= 2e8; }

// The lattice edge: the requested one, bounded so that the mesh stays within the budget.
double latticeEdge(const SegmentationParameters& p, const ImageField& f) {
  const double s0 = std::cbrt(f.voxelVolume());
  double L = p.edgeLength > 0.0 ? p.edgeLength : 3.0 * s0;
  if (!withinLatticeBudget(f.box().extent().prod(), L))
    throw ParameterError("edge length too small for this image (over 2e8 tetrahedra)");
  return L;
}

// A sign of life during the set-up (progress 0, no iteration yet); false when the caller
// asks to stop.
bool setUpAlive(const ProgressCallback& progress) { return !progress || progress(0.0, IterationReport{}); }

// The thin layers of the first classification when the run refines them (none otherwise).
// Voxels outside the model (a CT's padding) have no class: a band of them along the
// reconstruction circle is no layer.
ThinLayers thinLayersOf(const SegmentationParameters& p, const ImageGeometry& g,
                        const std::vector<std::uint8_t>& classes, const std::vector<std::uint8_t>& excluded = {}) {
  if (!p.refineThinLayers) return {};
  if (excluded.empty()) return ThinLayers(g.size, g.spacing, classes, kThinLayerVoxels);
  std::vector<std::uint8_t> inside = classes;
  for (std::size_t i = 0; i < excluded.size(); ++i)
    if (excluded[i]) inside[i] = 255;
  return ThinLayers(g.size, g.spacing, inside, kThinLayerVoxels);
}

// The first complex of both models: the lattice, fine where the first classification
// (classAt, classes) is not uniform and finer where it has thin layers, labelled by
// `initialLabels`.
Complex initialComplex(const DataTerm& data, const SegmentationParameters& p, const MemoryBudget& budget,
                       const std::function<int(const Vec3&)>& classAt, const VoxelClasses& classes,
                       const std::function<std::vector<Label>(const Complex&)>& initialLabels,
                       const ProgressCallback& progress, const ThinLayers& thin) {
  const ImageField& grid = data.grid();
  InitialMeshParameters ip;
  ip.edgeLength = latticeEdge(p, grid);
  ip.coarseLevels = p.initialCoarseLevels;
  ip.voxelVolume = grid.voxelVolume();
  // Refused before a byte of mesh is allocated when even the coarse lattice does not fit.
  const double lattice = initialLatticeTetrahedra(grid.box(), ip);
  budget.require(MemoryStage::InitialMesh, lattice, ip.edgeLength, "the initial lattice");
  budget.require(MemoryStage::Iterations, lattice, ip.edgeLength, "the iterations on the initial lattice");
  ip.maxTetrahedra = budget.maxTetrahedra();
  // Signs of life at 0 while the mesh is refined; a cancel stops the refinement, and the
  // run, which asks again first, ends there.
  if (progress) ip.alive = [&] { return setUpAlive(progress); };
  InitialMeshStats stats;
  std::function<bool(const Vec3&, const Vec3&)> thinIn;
  if (!thin.empty()) {
    ip.thinEdgeLength = kThinLayerEdgeFactor * ip.edgeLength;
    thinIn = [&thin](const Vec3& lo, const Vec3& hi) { return thin.anyIn(lo, hi); };
  }
  Complex c = buildInitialComplex(
      grid.box(), ip, classAt, [&](const Vec3& lo, const Vec3& hi) { return classes.uniformIn(lo, hi); }, &stats,
      thinIn);
  // The refinement stopped at the largest mesh that fits: the whole one does not.
  if (stats.overBudget) budget.refuseGrowth(static_cast<double>(c.tetCount()), ip.edgeLength, "the initial mesh");
  c.setAllLabels(initialLabels(c));
  setUpAlive(progress);
  c.compact(Complex::Order::Spatial);  // the refinement appended its tetrahedra at the end
  return c;
}

// The iteration loop shared by both models, from the initial complex. The coarsening
// leaves the vertices within an edge length of `thin`'s voxels where they are.
SegmentationResult run(Complex initial, DataTerm& data, const SegmentationParameters& p,
                       const MemoryBudget& budget, const ProgressCallback& progress, const ThinLayers& thin) {
  SegmentationResult r;
  // Progress never falls; the iterations take it to kIterationShare, the final fairing
  // and quality pass the rest; the set-up reports 0 (a sign of life on big images).
  constexpr double kIterationShare = 0.95;
  double reported = 0.0;
  IterationReport last;
  auto report = [&](double fraction) {
    reported = std::max(reported, std::min(1.0, fraction));
    return !progress || progress(reported, last);
  };
  const ImageField& grid = data.grid();
  const double s0 = std::cbrt(grid.voxelVolume());
  r.complex = std::move(initial);
  Complex& c = r.complex;
  const double L = c.edgeLength();  // latticeEdge(p, grid), as initialComplex set it
  r.stats.edgeLength = L;
  r.stats.phases = p.phases;
  r.stats.initialTetrahedra = c.tetCount();
  double estimate = std::max(budget.peakBytes(MemoryStage::Start, 0.0),
                             budget.peakBytes(MemoryStage::InitialMesh, static_cast<double>(c.tetCount())));
  if (!report(0.0)) r.stats.aborted = true;  // cancelled during the set-up

  const VoxelGrid vg{grid.size(), grid.spacing()};
  // Flat interface parts keep edges up to 3 L that the coarsening gives them (the same
  // flatness bound); curved ones are split beyond 2 L. Longer flat edges leave slivers on
  // flat interfaces that the FEM pass cannot remove.
  DeformParameters deformParameters = p.deform;
  if (p.coarseningInterval > 0 && p.coarsening.interface && deformParameters.repair.flatInterfaceEdge == 0.0) {
    deformParameters.repair.flatCurvature = p.coarsening.maxMeanCurvature / s0;
    deformParameters.repair.flatInterfaceEdge = 3.0;
  }
  InterfaceForces forces;
  std::vector<double> dtFactor, energyHistory;
  std::vector<Vec3> lastMove;
  std::vector<unsigned char> wasInterface;
  // Whether x lies within an edge length of a thin layer's voxel (ThinLayers.h), where
  // the initial mesh was refined: there the coarsening keeps the vertices and the steps
  // are those of the finer edge.
  const auto nearThin = [&thin, L](const Vec3& x) {
    return !thin.empty() && thin.anyIn(x - Vec3::Constant(L), x + Vec3::Constant(L));
  };
  // Per vertex of an iteration: the step's length, or one of these.
  constexpr double kNotOnInterface = -1.0, kFrozen = -2.0;
  std::vector<double> moveLength;
  CoarseningMemory coarseningMemory;
  RelabelParameters rp;
  rp.alpha = p.alpha;
  rp.voxelLength = s0;

  int calm = 0;  // iterations in a row below stopDisplacement
  const double freeze = p.freezeDisplacement * s0;
  auto t0 = Clock::now();
  labelVoxels(c, vg, r.voxels, /*fillVoxels=*/data.needsVoxelLabels());
  double eExt = data.updateMeansAndEnergy(r.voxels);
  r.stats.secondsLabelling += since(t0);

  for (int it = 1; it <= p.maxIterations && !r.stats.aborted; ++it) {
    // Refinement near interfaces grows the mesh.
    budget.require(MemoryStage::Iterations, static_cast<double>(c.tetCount()), L, "the mesh");
    estimate = std::max(estimate, budget.peakBytes(MemoryStage::Iterations, static_cast<double>(c.tetCount())));
    // Forces.
    t0 = Clock::now();
    computeInterfaceForces(c, data, p.alpha, s0, forces);
    const double eInt = p.alpha * forces.interfaceArea / (s0 * s0);
    const std::size_t nv = static_cast<std::size_t>(c.vertexCapacity());
    dtFactor.resize(nv, 1.0);
    lastMove.resize(nv, Vec3::Zero());
    wasInterface.resize(nv, 0);
    Destinations dest(c);
    // Each vertex's step on all threads (each writes its own entries); the sums after,
    // in index order.
    moveLength.assign(nv, kNotOnInterface);
    parallelFor(nv, 4096, [&](std::size_t begin, std::size_t end) {
      for (std::size_t vi = begin; vi < end; ++vi) {
        const Vertex v(static_cast<Index>(vi));
        if (!c.isAlive(v) || !c.isInterface(v) || forces.area[vi] <= 0.0) {
          wasInterface[vi] = 0;
          continue;
        }
        if (!wasInterface[vi]) {  // new on the interface: a topological event
          dtFactor[vi] = 1.0;
          lastMove[vi] = Vec3::Zero();
          wasInterface[vi] = 1;
        }
        Vec3 internal = forces.internal[vi];
        if (!c.isJunction(v)) {  // away from junctions only the normal part smooths
          const double nn = forces.normal[vi].norm();
          if (nn > 0.0) {
            const Vec3 n = forces.normal[vi] / nn;
            internal = internal.dot(n) * n;
          }
        }
        // Steps scale with the edge, the finer one around thin layers included.
        const double h = nearThin(c.position(v)) ? kThinLayerEdgeFactor * L : L;
        Vec3 move = -(p.timeStep * h * dtFactor[vi]) * (forces.external[vi] + internal);
        const double len = move.norm();
        if (len > p.maxDisplacement * h) move *= p.maxDisplacement * h / len;
        // Adaptive step: grow while the direction holds, shrink when it reverses.
        const double turn = move.dot(lastMove[vi]);
        if (turn > 0.0) dtFactor[vi] = std::min(3.0, dtFactor[vi] * 1.1);
        else if (turn < 0.0) dtFactor[vi] = std::max(0.1, dtFactor[vi] * 0.9);
        lastMove[vi] = move;
        moveLength[vi] = kFrozen;
        if (move.norm() < freeze) continue;
        moveLength[vi] = move.norm();
        dest.set(v, c.position(v) + move);
      }
    });
    double sumMove = 0.0;
    long moving = 0, interfaceVertices = 0;
    for (const double m : moveLength) {
      if (m == kNotOnInterface) continue;
      ++interfaceVertices;
      if (m == kFrozen) continue;
      sumMove += m;
      ++moving;
    }
    r.stats.secondsForces += since(t0);

    // Mesh: one DSC deformation.
    t0 = Clock::now();
    bool stop = false;
    deformParameters.afterSubstep = [&] {
      stop = !report(reported);
      return !stop;
    };
    deform(c, dest, deformParameters);
    deformParameters.afterSubstep = nullptr;
    r.stats.secondsMesh += since(t0);
    if (stop || !report(reported)) {  // signs of life within the iteration; the caller may stop here
      r.stats.iterations = it;
      r.stats.aborted = true;
      break;
    }

    // Signs of life between the iteration's passes; the caller may stop at each (this
    // iteration then counts).
    auto alive = [&] {
      if (report(reported)) return true;
      r.stats.aborted = true;
      r.stats.iterations = it;
      return false;
    };
    // Relabelling.
    if (p.relabelInterval > 0 && it % p.relabelInterval == 0) {
      t0 = Clock::now();
      r.stats.relabelled += relabelTets(c, data, rp);
      r.stats.secondsRelabel += since(t0);
      if (!alive()) break;
    }
    if (p.coarseningInterval > 0 && it % p.coarseningInterval == 0) {
      t0 = Clock::now();
      CoarseningParameters cp = p.coarsening;
      cp.maxMeanCurvature = p.coarsening.maxMeanCurvature / s0;
      cp.alive = [&] { report(reported); };  // a cancel is heard after the sweep
      if (!thin.empty()) cp.keep = nearThin;
      const CoarseningStats cs = coarsen(c, cp, &coarseningMemory);
      r.stats.internalCollapses += cs.internalCollapses;
      r.stats.interfaceCollapses += cs.interfaceCollapses;
      r.stats.secondsCoarsening += since(t0);
      r.stats.secondsMesh += since(t0);
      if (!alive()) break;
    }
    if (it % 10 == 0) {
      t0 = Clock::now();
      const std::vector<Index> vmap = c.compact(Complex::Order::Spatial);
      std::vector<double> f2(c.vertexCapacity(), 1.0);
      std::vector<Vec3> m2(c.vertexCapacity(), Vec3::Zero());
      std::vector<unsigned char> w2(c.vertexCapacity(), 0);
      std::vector<std::uint64_t> r2(c.vertexCapacity(), 0);
      for (std::size_t old = 0; old < vmap.size() && old < dtFactor.size(); ++old)
        if (vmap[old] != kNoIndex) {
          f2[vmap[old]] = dtFactor[old];
          m2[vmap[old]] = lastMove[old];
          w2[vmap[old]] = wasInterface[old];
          if (old < coarseningMemory.refusedAt.size()) r2[vmap[old]] = coarseningMemory.refusedAt[old];
        }
      coarseningMemory.refusedAt.swap(r2);
      dtFactor.swap(f2);
      lastMove.swap(m2);
      wasInterface.swap(w2);
      r.stats.secondsMesh += since(t0);
      if (!alive()) break;
    }

    // Labels and means for the next iteration, and the energy.
    t0 = Clock::now();
    labelVoxels(c, vg, r.voxels, /*fillVoxels=*/data.needsVoxelLabels());
    eExt = data.updateMeansAndEnergy(r.voxels);
    r.stats.secondsLabelling += since(t0);

    r.stats.iterations = it;
    r.stats.energyExternal = eExt;
    r.stats.energyInternal = eInt;
    // Over all interface vertices, the frozen ones with 0.
    const double meanMove = interfaceVertices > 0 ? sumMove / interfaceVertices / s0 : 0.0;
    const double energy = eExt + eInt;
    energyHistory.push_back(energy);
    last = IterationReport{it, eExt, eInt, meanMove, c.tetCount(), moving};
    // How far along: the iterations against the cap, the frozen share of the interface
    // (about 1 at convergence), or how close the energy's drop over the last window is
    // to the stopping rule's threshold, whichever is furthest.
    const double frozen = interfaceVertices > 0 ? 1.0 - static_cast<double>(moving) / interfaceVertices : 1.0;
    // The energy's lowest values within the last stopWindow iterations and before them.
    const int w = p.stopWindow;
    const bool windowed = w > 0 && static_cast<int>(energyHistory.size()) > w;
    double recent = 0.0, before = 0.0;
    if (windowed) {
      const auto end = energyHistory.end();
      recent = *std::min_element(end - w, end);
      before = *std::min_element(energyHistory.begin(), end - w);
    }
    const double threshold = p.stopEnergyChange * std::abs(before);
    double stalled = 0.0;
    if (windowed) stalled = before - recent > 0.0 ? std::min(1.0, threshold / (before - recent)) : 1.0;
    const double along = std::max({static_cast<double>(it) / std::max(1, p.maxIterations), frozen, stalled});
    if (!report(kIterationShare * along)) {
      r.stats.aborted = true;
      break;
    }
    // Stopping rules: the interface stands still, or the energy no longer drops.
    calm = meanMove < p.stopDisplacement ? calm + 1 : 0;
    if (calm >= std::max(1, p.stopCalmIterations)) {
      r.stats.converged = true;
      break;
    }
    if (windowed && static_cast<int>(energyHistory.size()) > 2 * w && recent > before - threshold) {
      r.stats.converged = true;
      break;
    }
  }
  r.stats.energyExternal = eExt;
  r.stats.memoryEstimateMB = estimate / 1e6;
  if (!r.stats.aborted && !report(kIterationShare)) r.stats.aborted = true;
  if (p.interfaceFairing && !r.stats.aborted) {
    t0 = Clock::now();
    InterfaceFairingParameters fp = p.fairing;
    fp.deform.repair = deformParameters.repair;
    fp.deform.linkFraction = deformParameters.linkFraction;
    r.stats.fairing = fairInterface(c, fp);
    r.stats.secondsFairing = since(t0);
    r.stats.secondsMesh += since(t0);
    if (!report(0.5 * (1.0 + kIterationShare))) r.stats.aborted = true;
  }
  if (p.finalQualityPass && !r.stats.aborted) {
    t0 = Clock::now();
    bool stopped = false;
    improveQuality(c, 3, kDefaultBlockSide, [&] {  // signs of life; the caller may stop here
      stopped = stopped || !report(reported);
      return !stopped;
    });
    if (stopped) r.stats.aborted = true;
    r.stats.secondsQualityPass = since(t0);
    r.stats.secondsMesh += since(t0);
  }
  c.compact(Complex::Order::Spatial);
  labelVoxels(c, vg, r.voxels);
  r.stats.energyExternal = data.updateMeansAndEnergy(r.voxels);
  r.stats.inconsistentRays = r.voxels.inconsistentCrossings;
  r.means = data.means();
  return r;
}

}  // namespace

// 2 voxel lengths for a sharp image in which an equilateral interface triangle of that
// edge tells the two closest phases apart at 3 sigma by its mean intensity (c sqrt(area
// / voxel area) >= 3 sigma) and whose lattice at that edge stays within the budget, 3
// otherwise. Edges between whole voxel lengths do worse than either (Benchmarks.md, the
// image model).
double defaultEdgeLength(const ImageModelEstimate& m, const ImageGeometry& g) {
  const double s0 = std::cbrt(g.spacing[0] * g.spacing[1] * g.spacing[2]);
  const double fine = 2.0;
  const double area = std::sqrt(3.0) / 4.0 * fine * fine;  // voxel areas
  const bool sharp = m.mixedness < kSharpMixedness;        // false for NaN
  const bool resolved = m.minContrast > 0.0 && m.minContrast * std::sqrt(area) >= 3.0 * m.noiseSigma;
  double volume = 1.0;
  for (int a = 0; a < 3; ++a) volume *= g.size[a] * g.spacing[a];
  return (sharp && resolved && withinLatticeBudget(volume, fine * s0) ? fine : 3.0) * s0;
}

namespace {

// Relabels everything by increasing mean (0 = darkest): tets, voxels and means.
void orderLabelsByMean(SegmentationResult& r) {
  const int n = static_cast<int>(r.means.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return r.means[a] < r.means[b]; });
  std::vector<int> rank(n);
  for (int k = 0; k < n; ++k) rank[order[k]] = k;
  bool identity = true;
  for (int k = 0; k < n; ++k) identity &= rank[k] == k;
  if (identity) return;
  std::vector<Label> labels(r.complex.tetCapacity(), 0);
  for (Index t = 0; t < r.complex.tetCapacity(); ++t)
    if (r.complex.isAlive(Tet(t))) labels[t] = rank[r.complex.label(Tet(t))];
  r.complex.setAllLabels(labels);
  for (auto& l : r.voxels.labels) l = static_cast<std::uint8_t>(rank[l]);
  std::vector<double> m(n);
  for (int k = 0; k < n; ++k) m[rank[k]] = r.means[k];
  r.means = m;
}

void requireFinite(const FloatVolume& v, const char* what) {
  if (v.voxels.empty()) throw InputError(std::string(what) + ": empty image");
  for (float x : v.voxels)
    if (!std::isfinite(x)) throw InputError(std::string(what) + ": NaN or infinite voxels");
}

}  // namespace

namespace {

// Voxels outside the model take the lowest value inside it, so that smoothing and
// sampling see the darkest phase there; the histograms, the noise estimate and the data
// term leave them out. Returns how many there are.
long fillExcludedVoxels(FloatVolume& rescaled, const std::vector<std::uint8_t>& excluded) {
  if (excluded.empty()) return 0;
  if (excluded.size() != rescaled.voxels.size()) throw ParameterError("the mask must have one value per voxel");
  long count = 0;
  float lowest = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < excluded.size(); ++i) {
    if (excluded[i]) ++count;
    else lowest = std::min(lowest, rescaled.voxels[i]);
  }
  if (count == static_cast<long>(excluded.size())) throw InputError("image: every voxel is masked out");
  for (std::size_t i = 0; i < excluded.size(); ++i)
    if (excluded[i]) rescaled.voxels[i] = lowest;
  return count;
}

// The histogram of the voxels in the model, 256 bins over [0, 1].
IntensityHistogram histogramInside(const FloatVolume& image, const std::vector<std::uint8_t>& excluded) {
  if (excluded.empty()) return computeHistogram(image, 256);
  FloatVolume inside;
  inside.geometry = image.geometry;
  // Reserved: a CT's padding leaves most of a large volume inside, too big to grow by doubling.
  const auto outside = std::count_if(excluded.begin(), excluded.end(), [](std::uint8_t e) { return e != 0; });
  inside.voxels.reserve(image.voxels.size() - static_cast<std::size_t>(outside));
  for (std::size_t i = 0; i < image.voxels.size(); ++i)
    if (!excluded[i]) inside.voxels.push_back(image.voxels[i]);
  inside.geometry.size = {static_cast<int>(inside.voxels.size()), 1, 1};
  return computeHistogram(inside, 256);
}

FloatVolume oneVoxelGaussian(const FloatVolume& rescaled) {
  const auto& s = rescaled.geometry.spacing;
  return gaussianBlur(rescaled, std::cbrt(s[0] * s[1] * s[2]));
}

// The image the start is made on: the edge-preserving diffusion (default), which
// reports 0 after each step, or a Gaussian of one voxel.
FloatVolume startImage(const FloatVolume& rescaled, const SegmentationParameters& p,
                       const ProgressCallback& progress = {}) {
  if (p.startSmoothing != StartSmoothing::EdgePreserving) return oneVoxelGaussian(rescaled);
  DiffusionParameters dp = p.startDiffusion;
  if (progress) dp.afterStep = [&] { setUpAlive(progress); };
  return edgePreservingDiffusion(rescaled, dp);
}

PhaseCountParameters phaseCountParameters(const SegmentationParameters& p) {
  PhaseCountParameters cp;
  cp.maxPhases = p.autoMaxPhases;
  cp.alpha = p.alpha;
  return cp;
}

// `rescaled` becomes the data term's image. `start`: the first labelling, made ready by
// prepareInitialLabels with given.phases its count, or empty for the thresholds of the
// smoothed image.
SegmentationResult segmentIntensityOnThreads(FloatVolume&& rescaled, const SegmentationParameters& given,
                                             const ProgressCallback& progress, std::vector<std::uint8_t> excluded,
                                             std::vector<std::uint8_t> start = {}) {
  const auto started = Clock::now();
  // The memory this run may reach, fixed now, before the smoothed copies are made.
  MemoryBudget budget = MemoryBudget::forRun(given.memoryLimitMB, rescaled.voxels.size());
  if (given.blurSigma > 0.0) budget.addBlurModel();
  if (given.refineThinLayers) budget.addThinLayers();
  budget.require(MemoryStage::Start, 0.0, 0.0, "the smoothed start");
  requireFinite(rescaled, "image");
  SegmentationParameters p = given;
  const long excludedCount = fillExcludedVoxels(rescaled, excluded);
  if (excludedCount == 0) excluded.clear();
  const bool fromLabels = !start.empty();
  const ImageGeometry geometry = rescaled.geometry;
  std::optional<FloatVolume> smoothed;
  if (!fromLabels) smoothed = startImage(rescaled, p, progress);
  setUpAlive(progress);
  // One histogram of the smoothed image serves the phase count and the thresholds.
  const IntensityHistogram startHistogram = fromLabels ? IntensityHistogram{} : histogramInside(*smoothed, excluded);
  PhaseCountChoice choice;
  if (!fromLabels && p.phases == kAutoPhases) {
    choice = choosePhaseCount(rescaled, *smoothed, startHistogram, excluded, phaseCountParameters(p), [&] {
      setUpAlive(progress);
    });
    p.phases = choice.phases;
  }
  // The first classification: thresholds on the smoothed image (noise widens the
  // histogram's modes), a Gaussian mixture by default, multi-level Otsu on request.
  auto classify = [&](const FloatVolume& image, const IntensityHistogram& h, std::vector<double>& thresholds) {
    thresholds = p.initialisation == Initialisation::Otsu ? otsuThresholds(h, p.phases)
                                                          : fitMixtureThresholds(h, p.phases).thresholds;
    std::vector<std::uint8_t> classes;
    thresholdClasses(image, thresholds, classes);
    return classes;
  };
  std::vector<double> thresholds;
  std::vector<std::uint8_t> voxelClass =
      fromLabels ? std::move(start) : classify(*smoothed, startHistogram, thresholds);
  // With the scanner's blur in the model, the bands that the smoothing's ramps leave of an
  // intermediate class are re-decided on the unsmoothed image (RampBands.h): the blur
  // model explains a ramp, and a band left in the first mesh stays there.
  RampBandStats ramps;
  if (!fromLabels && p.blurSigma > 0.0)
    ramps = resolveRampBands(rescaled.geometry.size, rescaled.voxels, excluded, voxelClass, kThinLayerVoxels,
                             &smoothed->voxels);
  setUpAlive(progress);
  // The image model (sharpness, noise, contrast) is measured on the classes of the image
  // smoothed by a Gaussian of one voxel, the classification its thresholds (kSharpMixedness,
  // the edge rule) were calibrated on: the start's own classes when it is that smoothing.
  ImageModelEstimate model;
  {
    std::vector<std::uint8_t> gaussianClasses;
    if (p.startSmoothing == StartSmoothing::Gaussian && !fromLabels) {
      gaussianClasses = voxelClass;
    } else {
      const FloatVolume gaussian = oneVoxelGaussian(rescaled);
      std::vector<double> gaussianThresholds;
      gaussianClasses = classify(gaussian, histogramInside(gaussian, excluded), gaussianThresholds);
      setUpAlive(progress);
    }
    for (std::size_t i = 0; i < excluded.size(); ++i)
      if (excluded[i]) gaussianClasses[i] = 255;  // no class: not measured
    model = estimateImageModel(rescaled, gaussianClasses, p.phases);
  }
  setUpAlive(progress);

  // The defaults the image decides: its sampling and the edge length.
  const bool nearest = p.sampling == Sampling::Nearest ||
                       (p.sampling == Sampling::Auto && model.mixedness < kSharpMixedness);
  const auto interpolation = nearest ? ImageField::Interpolation::Nearest : ImageField::Interpolation::Linear;
  SegmentationParameters q = p;
  if (q.edgeLength == 0.0) q.edgeLength = defaultEdgeLength(model, rescaled.geometry);

  const ThinLayers thin = thinLayersOf(q, geometry, voxelClass, excluded);
  DataTerm data = DataTerm::intensity(ImageField(std::move(rescaled), interpolation), p.phases, std::move(excluded),
                                      p.blurSigma);
  Complex initial;
  {
    const VoxelClasses classes(geometry.size, geometry.spacing, std::move(voxelClass));
    // The initial mesh holds the first classification, a voxel classification: the
    // smoothed image is read at the nearest voxel, as the classes were made. Trilinear
    // reads would blur a structure one or two voxels thick into its neighbours' class
    // before the first iteration.
    std::optional<ImageField> smoothField;
    if (smoothed) {
      smoothField.emplace(std::move(*smoothed), ImageField::Interpolation::Nearest);
      smoothed.reset();
    }
    auto classAt = [&](const Vec3& x) { return classes.nearest(x); };
    auto init = [&](const Complex& c) {
      // The thresholds on each tetrahedron's mean intensity in the smoothed image they
      // were found on (the nearest voxels' values at about one sample per voxel), or,
      // from a given labelling, the label most of those samples' nearest voxels hold
      // (the lowest of a tie); the class of its uniform surroundings where they have one.
      std::vector<Label> labels(c.tetCapacity(), 0);
      const ImageField& f = data.grid();
      parallelFor(static_cast<std::size_t>(c.tetCapacity()), 2048, [&](std::size_t begin, std::size_t end) {
        static thread_local std::vector<Vec3> pts;
        static thread_local std::vector<int> votes;
        for (std::size_t ti = begin; ti < end; ++ti) {
          const Tet t(static_cast<Index>(ti));
          if (!c.isAlive(t)) continue;
          const Box b = c.bounds(t);
          const int uniform = classes.uniformIn(b.lo, b.hi);
          if (uniform >= 0) {
            labels[ti] = static_cast<Label>(uniform);
            continue;
          }
          tetSamplePoints(c, t, f.voxelVolume(), pts);
          if (fromLabels) {
            votes.assign(static_cast<std::size_t>(p.phases), 0);
            for (const Vec3& x : pts) ++votes[static_cast<std::size_t>(classes.nearest(x))];
            labels[ti] = static_cast<Label>(std::max_element(votes.begin(), votes.end()) - votes.begin());
            continue;
          }
          double mean = 0.0;
          for (const Vec3& x : pts) mean += smoothField->sample(x);
          mean /= static_cast<double>(pts.size());
          labels[ti] = static_cast<Label>(thresholdClass(thresholds, mean));
        }
      });
      return labels;
    };
    initial = initialComplex(data, q, budget, classAt, classes, init, progress, thin);
  }
  const double secondsStart = since(started);
  SegmentationResult r = run(std::move(initial), data, q, budget, progress, thin);
  r.stats.secondsStart = secondsStart;
  r.stats.thinLayerVoxels = thin.count();
  r.stats.rampBandVoxels = ramps.changed;
  r.stats.imageModel = model;
  r.stats.nearestSampling = nearest;
  orderLabelsByMean(r);
  const double voxels = static_cast<double>(r.voxels.labels.size());
  r.stats.warnings = phaseWarnings(r.voxels.labels, q.phases, r.means,
                                   voxels > 0.0 ? std::sqrt(r.stats.energyExternal / voxels) : 0.0);
  r.stats.phaseCountCandidates = choice.candidates;
  r.stats.excludedVoxels = excludedCount;
  return r;
}

SegmentationResult segmentProbabilitiesOnThreads(std::vector<FloatVolume>&& maps,
                                                 const SegmentationParameters& p,
                                                 const ProgressCallback& progress) {
  const auto started = Clock::now();
  if (maps.size() < 2) throw ParameterError("the probability model needs at least 2 maps");
  if (p.blurSigma > 0.0)
    throw ParameterError("the blur model applies to intensity images, not to probability maps (blur sigma 0)");
  SegmentationParameters q = p;
  q.phases = static_cast<int>(maps.size());
  validateParameters(q, maps[0].geometry);
  MemoryBudget budget =
      MemoryBudget::forProbabilityRun(q.memoryLimitMB, maps[0].voxels.size(), static_cast<int>(maps.size()));
  if (q.refineThinLayers) budget.addThinLayers();
  budget.require(MemoryStage::Start, 0.0, 0.0, "the probability model");
  for (const FloatVolume& m : maps) {
    requireFinite(m, "probability map");
    if (!(m.geometry == maps[0].geometry))
      throw InputError("probability maps must share one geometry");
  }
  const ImageGeometry geometry = maps[0].geometry;
  std::vector<ImageField> fields;
  for (FloatVolume& m : maps) fields.emplace_back(std::move(m));  // the model's own, not a copy
  maps.clear();
  DataTerm data = DataTerm::probability(std::move(fields));
  auto init = [&](const Complex& c) {
    std::vector<double> cost;
    tetMeanCosts(c, data, cost);
    const int n = data.phases();
    std::vector<Label> labels(c.tetCapacity(), 0);
    for (Index t = 0; t < c.tetCapacity(); ++t) {
      const double* k = &cost[static_cast<std::size_t>(t) * n];
      labels[t] = static_cast<Label>(std::min_element(k, k + n) - k);  // max probability
    }
    return labels;
  };
  // The most probable phase (the first of equals), at a point or at a voxel.
  auto mostProbable = [&](const auto& probabilityOf) {
    int best = 0;
    double top = -1.0;
    for (int k = 0; k < q.phases; ++k) {
      const double v = probabilityOf(k);
      if (v > top) {
        top = v;
        best = k;
      }
    }
    return best;
  };
  auto classAt = [&](const Vec3& x) { return mostProbable([&](int k) { return data.map(k).sample(x); }); };
  std::vector<std::uint8_t> voxelClass(geometry.voxelCount());
  for (std::size_t i = 0; i < voxelClass.size(); ++i)
    voxelClass[i] = static_cast<std::uint8_t>(mostProbable([&](int k) { return data.map(k).voxel(i); }));
  Complex initial;
  const ThinLayers thin = thinLayersOf(q, geometry, voxelClass);
  {
    const VoxelClasses classes(geometry.size, geometry.spacing, std::move(voxelClass));
    initial = initialComplex(data, q, budget, classAt, classes, init, progress, thin);
  }
  const double secondsStart = since(started);
  SegmentationResult r = run(std::move(initial), data, q, budget, progress, thin);
  r.stats.secondsStart = secondsStart;
  r.stats.thinLayerVoxels = thin.count();
  r.means.assign(q.phases, 0.0);  // no intensity means in this model
  r.stats.warnings = phaseWarnings(r.voxels.labels, q.phases, {}, 0.0);
  return r;
}

}  // namespace

namespace {

// The index of `name` among `names`; ParameterError "a, b or c, got 'name'" otherwise.
template <std::size_t N>
int choiceNamed(const char* const (&names)[N], const std::string& name) {
  std::string list;
  for (std::size_t i = 0; i < N; ++i) {
    if (name == names[i]) return static_cast<int>(i);
    list += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + std::string(names[i]);
  }
  throw ParameterError(list + ", got '" + name + "'");
}

}  // namespace

Initialisation initialisationNamed(const std::string& name) {
  return static_cast<Initialisation>(choiceNamed(kInitialisationNames, name));
}

Sampling samplingNamed(const std::string& name) { return static_cast<Sampling>(choiceNamed(kSamplingNames, name)); }

SegmentationResult segmentIntensity(const FloatVolume& rescaled, const SegmentationParameters& p,
                                    const ProgressCallback& progress) {
  validateParameters(p, rescaled.geometry);
  return segmentIntensity(FloatVolume(rescaled), p, progress);
}

SegmentationResult segmentIntensity(FloatVolume&& rescaled, const SegmentationParameters& p,
                                    const ProgressCallback& progress) {
  validateParameters(p, rescaled.geometry);
  SegmentationResult r;
  withThreads(p.threads, [&] { r = segmentIntensityOnThreads(std::move(rescaled), p, progress, {}); });
  return r;
}

SegmentationResult segmentIntensity(FloatVolume&& rescaled, std::vector<std::uint8_t> excluded,
                                    const SegmentationParameters& p, const ProgressCallback& progress) {
  validateParameters(p, rescaled.geometry);
  SegmentationResult r;
  withThreads(p.threads, [&] {
    r = segmentIntensityOnThreads(std::move(rescaled), p, progress, std::move(excluded));
  });
  return r;
}

int prepareInitialLabels(std::vector<std::uint8_t>& labels, const std::vector<std::uint8_t>& excluded, int phases) {
  if (!excluded.empty() && excluded.size() != labels.size())
    throw ParameterError("the initial labels and the mask differ in size");
  std::vector<std::size_t> count(256, 0), inside(256, 0);
  for (std::size_t v = 0; v < labels.size(); ++v) {
    ++count[labels[v]];
    if (excluded.empty() || !excluded[v]) ++inside[labels[v]];
  }
  const int first = count[0] == 0 ? 1 : 0;  // 1..N: shifted down
  if (count[255] > 0 && first == 0)
    throw ParameterError("the initial labels hold label 255: at most 255 phases, labels 0..254");
  int n = 0;
  while (first + n < 256 && count[static_cast<std::size_t>(first + n)] > 0) ++n;
  for (int l = first + n; l < 256; ++l)
    if (count[static_cast<std::size_t>(l)] > 0)
      throw ParameterError("the initial labels hold label " + std::to_string(l) + " but no voxel of label " +
                           std::to_string(first + n) + ": give labels 0..N-1 (or 1..N), each on some voxel");
  if (n < 2) throw ParameterError("the initial labels hold one label only: a segmentation needs two phases");
  for (int l = first; l < first + n; ++l)
    if (inside[static_cast<std::size_t>(l)] == 0)
      throw ParameterError("the initial labels hold label " + std::to_string(l) +
                           " only on voxels outside the model (the mask or the padding)");
  if (phases != kAutoPhases && phases != n)
    throw ParameterError("the initial labels hold " + std::to_string(n) + " labels, not the " +
                         std::to_string(phases) + " phases asked for");
  if (first == 1)
    for (std::uint8_t& l : labels) --l;
  return n;
}

SegmentationResult segmentIntensityFromLabels(FloatVolume&& rescaled, std::vector<std::uint8_t> start,
                                              std::vector<std::uint8_t> excluded, const SegmentationParameters& p,
                                              const ProgressCallback& progress) {
  validateParameters(p, rescaled.geometry);
  if (start.size() != rescaled.geometry.voxelCount())
    throw ParameterError("the initial labels hold " + std::to_string(start.size()) + " voxels, the image " +
                         std::to_string(rescaled.geometry.voxelCount()));
  if (p.initialisation == Initialisation::Otsu)
    throw ParameterError("initial labels replace the thresholds of the Otsu initialisation: give one of them");
  SegmentationParameters q = p;
  q.phases = prepareInitialLabels(start, excluded, p.phases);
  SegmentationResult r;
  withThreads(p.threads, [&] {
    r = segmentIntensityOnThreads(std::move(rescaled), q, progress, std::move(excluded), std::move(start));
  });
  return r;
}

PhaseCountChoice automaticPhaseCount(FloatVolume rescaled, const std::vector<std::uint8_t>& excluded,
                                     const SegmentationParameters& p) {
  validateParameters(p, rescaled.geometry);
  requireFinite(rescaled, "image");
  PhaseCountChoice choice;
  withThreads(p.threads, [&] {
    fillExcludedVoxels(rescaled, excluded);
    const FloatVolume smoothed = startImage(rescaled, p);
    choice = choosePhaseCount(rescaled, smoothed, histogramInside(smoothed, excluded), excluded,
                              phaseCountParameters(p));
  });
  return choice;
}

SegmentationResult segmentProbabilities(const std::vector<FloatVolume>& maps,
                                        const SegmentationParameters& p,
                                        const ProgressCallback& progress) {
  return segmentProbabilities(std::vector<FloatVolume>(maps), p, progress);
}

SegmentationResult segmentProbabilities(std::vector<FloatVolume>&& maps, const SegmentationParameters& p,
                                        const ProgressCallback& progress) {
  SegmentationResult r;
  withThreads(p.threads, [&] { r = segmentProbabilitiesOnThreads(std::move(maps), p, progress); });
  return r;
}

}  // namespace dsc
