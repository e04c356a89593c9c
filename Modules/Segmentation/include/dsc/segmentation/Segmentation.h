// The segmentation: an N-phase piecewise-constant Mumford-Shah model evolved on a
// Deformable Simplicial Complex that tiles the image box. Each iteration: voxel labels
// and phase means from the complex, forces on the interface, one DSC deformation, and
// every few iterations relabelling of tetrahedra.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "dsc/image/EdgePreservingDiffusion.h"
#include "dsc/image/PhaseCount.h"
#include "dsc/image/Volume.h"
#include "dsc/mesh/Coarsening.h"
#include "dsc/mesh/Complex.h"
#include "dsc/mesh/Deform.h"
#include "dsc/mesh/InterfaceFairing.h"
#include "dsc/segmentation/ImageModel.h"
#include "dsc/segmentation/VoxelLabelling.h"

namespace dsc {

// How the intensity model labels the initial lattice (thresholds on the smoothed image,
// see SegmentationParameters::startSmoothing, applied to each tetrahedron's mean intensity).
enum class Initialisation {
  Mixture,  // Gaussian mixture (EM): keeps small phases with distinct modes (default)
  Otsu,     // multi-level Otsu: maximal between-class variance
};

// How the intensity model reads the image between voxel centres.
enum class Sampling {
  // Nearest when the image is sharp (ImageModelEstimate::mixedness measured and below
  // kSharpMixedness: the voxels between two phases are of one or the other, so a
  // trilinear ramp would invent the values of the phases between), trilinear otherwise.
  Auto,
  Linear,   // trilinear: sub-voxel interfaces from partial-volume voxels
  Nearest,  // each voxel's value on its cell
};
constexpr double kSharpMixedness = 0.2;
// refineThinLayers: layers up to this many voxels thick, refined to this fraction of the
// edge.
constexpr int kThinLayerVoxels = 2;
constexpr double kThinLayerEdgeFactor = 0.5;

// The spellings of the choices, in enum order: the command line's, the Slicer panel's
// and Python's.
inline constexpr const char* kInitialisationNames[] = {"mixture", "otsu"};
inline constexpr const char* kSamplingNames[] = {"auto", "linear", "nearest"};
inline const char* initialisationName(Initialisation i) { return kInitialisationNames[static_cast<int>(i)]; }
inline const char* samplingName(Sampling s) { return kSamplingNames[static_cast<int>(s)]; }

// The choice called `name` (one of the spellings above). ParameterError naming the
// choices otherwise.
Initialisation initialisationNamed(const std::string& name);
Sampling samplingNamed(const std::string& name);

// The engine's deformation settings as the segmentation uses them: a tetrahedron whose
// improvement failed is retried only once its quality dropped by 0.05 (the interface
// moves at every sub-step, so its neighbourhood always changed).
inline DeformParameters segmentationDeformParameters() {
  DeformParameters d;
  d.repair.retryQualityDrop = 0.05;
  return d;
}

// The smoothing of the image the first classification is made on (intensity model).
enum class StartSmoothing {
  EdgePreserving,  // nonlinear diffusion (EdgePreservingDiffusion.h): thin layers survive (default)
  Gaussian,        // a Gaussian of one voxel length
};

struct SegmentationParameters {
  Initialisation initialisation = Initialisation::Mixture;
  StartSmoothing startSmoothing = StartSmoothing::EdgePreserving;
  DiffusionParameters startDiffusion;
  Sampling sampling = Sampling::Auto;  // intensity model only; probability maps: trilinear
  // N, 2..255 (the probability model: the number of maps), or kAutoPhases (intensity
  // model): the count of lowest energy at this alpha, 2..autoMaxPhases (PhaseCount.h).
  int phases = 3;
  int autoMaxPhases = 6;
  double alpha = 0.1;            // weight of the interface area, in voxel units (see README)
  // The scanner's blur (intensity model): the standard deviation, in mm, of a Gaussian
  // point-spread function. Above 0 the image is compared with the segmentation blurred
  // by it (DataTerm.h), so that a phase thinner than the blur keeps its own mean and is
  // not taken in by a neighbour for looking dimmer; at most kMaxGaussianScaleVoxels
  // voxel lengths of the smallest spacing. 0: the paper's model.
  double blurSigma = 0.0;
  // Initial edge near interfaces, mm. 0: from the image (intensity model): 2 voxel
  // lengths for a sharp image (mixedness below kSharpMixedness) where an equilateral
  // triangle of that edge averages enough voxels to tell the two closest phases apart at
  // 3 sigma (contrast c, noise sigma of ImageModelEstimate: c sqrt(sqrt(3)) >= 3 sigma,
  // i.e. sigma / c <= 0.44); 3 otherwise and for probability maps. In a sharp image only
  // the mesh rounds creases and junctions, so finer triangles pay; on noisy images each
  // vertex would average too few voxels, and in blurred ones (every scanner's) the blur
  // has rounded them already: there 2 voxels cost about twice the time for little.
  double edgeLength = 0.0;
  // Layers (sheets) of the first classification (or of the given labels) at most
  // kThinLayerVoxels thick, e.g. a coating or a membrane, get a finer initial edge
  // (kThinLayerEdgeFactor times the edge) around them (ThinLayers.h), so that they are
  // in the first mesh, and keep it: within an edge length of them the coarsening leaves
  // the vertices and the steps are those of the finer edge. Elsewhere the edge stays.
  // Off by default: on a blurred scan a band of partial-volume voxels between two phases
  // is thin as well, and refining it costs 2-3 times the time.
  bool refineThinLayers = false;
  // The initial lattice is 2^initialCoarseLevels times coarser where the first
  // classification is uniform, refined by bisection near its interfaces (0: uniform).
  int initialCoarseLevels = 1;
  int maxIterations = 200;       // cap
  int relabelInterval = 5;       // relabel tetrahedra every this many iterations (0 = never)
  double timeStep = 1.0;         // times the edge length: displacement per unit velocity
  double maxDisplacement = 0.5;  // times the edge length, per iteration
  // Stop when the mean interface displacement (over all interface vertices, the frozen
  // ones below counting 0) stays below stopDisplacement (voxel lengths; the paper's
  // 0.01) for stopCalmIterations iterations in a row, or when the
  // energy has not dropped by stopEnergyChange (relative) within the last stopWindow
  // iterations: on noisy images the energy keeps creeping down as the interface
  // jitters, and this rule ends that plateau.
  double stopDisplacement = 0.01;
  // The active set: an interface vertex whose step this iteration is shorter than this
  // (voxel lengths) stays where it is, and its star is not repaired. Its adaptive step
  // keeps following the forces, so a vertex that creeps one way grows its step and
  // wakes, while one that jitters about its data equilibrium (the noise floor of real
  // scans) shrinks its step and stays frozen. 0 = every vertex moves.
  double freezeDisplacement = 0.05;
  int stopCalmIterations = 3;
  double stopEnergyChange = 1e-3;
  int stopWindow = 10;
  DeformParameters deform = segmentationDeformParameters();
  // Adaptivity (paper section 4): coarsen every this many iterations (0 = never). The
  // curvature bound is in voxel units here (the paper's 0.03 per voxel) and converted.
  int coarseningInterval = 5;
  CoarseningParameters coarsening;
  // Feature-preserving fairing of the converged interface (bilateral normal filtering),
  // which removes the vertices' noise scatter at their data equilibrium; creases and
  // junctions stay. Its moves use the repair settings of the iterations.
  bool interfaceFairing = true;
  InterfaceFairingParameters fairing;
  bool finalQualityPass = true;  // improve the worst elements at the end, interfaces kept
  // Worker threads for the voxel passes, the forces, the relabelling and the mesh work
  // (0 = all cores). The result is the same for every thread count.
  int threads = 0;
  // Memory the run may reach, in MB (1e6 bytes); 0 = what the machine, or the process's
  // cgroup, has free when it starts (plus what the process holds already). A mesh that
  // would outgrow it is refused (ParameterError) instead of exhausting the machine.
  double memoryLimitMB = 0.0;
};

// One line of progress; the callback returns false to abort.
struct IterationReport {
  int iteration = 0;
  double energyExternal = 0.0, energyInternal = 0.0;
  double meanDisplacement = 0.0;  // voxel lengths, over all interface vertices
  long tetrahedra = 0;
  long activeVertices = 0;  // interface vertices given a destination this iteration
};
using ProgressCallback = std::function<bool(double fraction, const IterationReport&)>;

struct SegmentationStats {
  int iterations = 0;
  bool converged = false;  // a stopping rule fired before the cap
  bool aborted = false;
  // secondsStart: from the model's input to the first iteration (the smoothed start, the
  // first classification, the image model, the initial complex).
  // secondsMesh includes the coarsening, the fairing and the quality pass, also given apart.
  double secondsStart = 0;
  double secondsForces = 0, secondsMesh = 0, secondsRelabel = 0, secondsLabelling = 0;
  double secondsCoarsening = 0, secondsQualityPass = 0, secondsFairing = 0;
  long initialTetrahedra = 0;
  // The memory budget's estimate of the run's peak, MB (1e6 bytes): the largest over the
  // start, the initial mesh and every iteration's mesh (MemoryBudget.h).
  double memoryEstimateMB = 0.0;
  long relabelled = 0;
  long internalCollapses = 0, interfaceCollapses = 0;  // by the coarsening
  InterfaceFairingStats fairing;
  double energyExternal = 0.0, energyInternal = 0.0;
  long inconsistentRays = 0;  // voxel-labelling tie events in the final pass
  // What the defaults were derived from, and what they became.
  ImageModelEstimate imageModel;  // intensity model only
  bool nearestSampling = false;
  long thinLayerVoxels = 0;  // voxels of thin layers refined (refineThinLayers)
  long rampBandVoxels = 0;   // voxels of the first classification's ramps re-decided (blurSigma; RampBands.h)
  double edgeLength = 0.0;        // mm, the lattice edge used
  // phases = kAutoPhases: the counts tried and their energies (PhaseCount.h).
  std::vector<PhaseCountCandidate> phaseCountCandidates;
  int phases = 0;                 // the number of phases segmented
  long excludedVoxels = 0;        // voxels outside the model (segmentIntensity with a mask)
  // What the user should know about the result, one sentence each with its evidence
  // (e.g. a phase that holds almost no voxels, or two phases whose means the noise
  // cannot tell apart).
  std::vector<std::string> warnings;
};

struct SegmentationResult {
  Complex complex;              // engine frame (spacing applied, not direction/origin)
  VoxelLabelling voxels;        // label of every voxel centre, in the input's grid
  std::vector<double> means;    // per phase, in label order (increasing for intensities)
  SegmentationStats stats;
};

// Intensity model: `rescaled` holds intensities in [0, 1]; labels are ordered by
// increasing phase mean (0 = darkest). Initialisation: the thresholds of
// SegmentationParameters::initialisation (a Gaussian mixture, or multi-level Otsu) on
// the smoothed image, applied to each tetrahedron's mean intensity.
SegmentationResult segmentIntensity(const FloatVolume& rescaled, const SegmentationParameters& p,
                                    const ProgressCallback& progress = {});
// The same, taking the image over (one copy of the volume less in memory).
SegmentationResult segmentIntensity(FloatVolume&& rescaled, const SegmentationParameters& p,
                                    const ProgressCallback& progress = {});

// The same with a mask: excluded holds one byte per voxel (or is empty), nonzero for voxels
// outside the model, such as the padding around a CT's reconstruction circle (see
// PaddingMask.h). They cost nothing for every phase, take no part in the thresholds, the
// noise estimate or the means, and are labelled by the mesh around them (the darkest
// phase where nothing else reaches). InputError when every voxel is excluded.
SegmentationResult segmentIntensity(FloatVolume&& rescaled, std::vector<std::uint8_t> excluded,
                                    const SegmentationParameters& p, const ProgressCallback& progress = {});

// The same started from a labelling instead of the thresholds: `start` holds one label
// per voxel (x fastest), as prepareInitialLabels takes it, for N phases (p.phases must be
// N or kAutoPhases): a previous segmentation, a label map drawn by hand, or a phantom's
// truth (to see where the model's minimum lies near it). Each tetrahedron of the
// initial mesh takes the label most of its samples' nearest voxels hold. The labels
// come out ordered by their means, as always. ParameterError for a start of another
// size, one prepareInitialLabels refuses, or with p.initialisation Otsu (the start
// replaces the thresholds).
SegmentationResult segmentIntensityFromLabels(FloatVolume&& rescaled, std::vector<std::uint8_t> start,
                                              std::vector<std::uint8_t> excluded, const SegmentationParameters& p,
                                              const ProgressCallback& progress = {});

// A start labelling made ready: labels 0..N-1, or 1..N where no voxel holds 0 (segments
// that cover the image, as Slicer exports them), shifted down to 0..N-1; every label on
// some voxel inside the model (excluded: one byte per voxel, nonzero outside, as
// segmentIntensity's mask; or empty); N >= 2, and N = phases unless phases is
// kAutoPhases. Returns N; ParameterError saying what is wrong otherwise.
int prepareInitialLabels(std::vector<std::uint8_t>& labels, const std::vector<std::uint8_t>& excluded, int phases);

// The count phases = kAutoPhases chooses for this image and mask (as segmentIntensity
// takes them), with every candidate's energy: what `--info` reports before a run.
PhaseCountChoice automaticPhaseCount(FloatVolume rescaled, const std::vector<std::uint8_t>& excluded,
                                     const SegmentationParameters& p);

// The intensity model's default edge length in mm (SegmentationParameters::edgeLength =
// 0) for an image of geometry g whose estimate is m: 2 or 3 voxel lengths, 3 also where a
// lattice of 2 would exceed the budget of 2e8 initial tetrahedra (about 640^3 voxels).
double defaultEdgeLength(const ImageModelEstimate& m, const ImageGeometry& g);

// Probability model (paper Eq. 8): one map per phase on one grid, values in [0, 1];
// label k is map k. Initialisation: the arg-max phase of each tetrahedron.
SegmentationResult segmentProbabilities(const std::vector<FloatVolume>& maps,
                                        const SegmentationParameters& p,
                                        const ProgressCallback& progress = {});
// The same, taking the maps over (they are the model's fields; `maps` is left empty):
// one copy of the maps less for the whole run.
SegmentationResult segmentProbabilities(std::vector<FloatVolume>&& maps, const SegmentationParameters& p,
                                        const ProgressCallback& progress = {});

}  // namespace dsc
