// A Potts model on the voxel grid minimised by iterated conditional modes (ICM): the
// strongest voxel baseline, the voxel analogue of the DSC model's piecewise-constant
// data term plus interface length.
//
// Energy of labels L with phase means c:
//   E(L, c) = sum_v (I_v - c_{L_v})^2 + beta * #{6-neighbour pairs (u, v) : L_u != L_v}
// Pairs are counted in index space (every face neighbour weighs 1, whatever the
// spacing), so beta is in squared-intensity units per voxel face.
#pragma once

#include <vector>

#include "dsc/image/Volume.h"

namespace dsc::baselines {

struct PottsResult {
  LabelVolume labels;          // 0..N-1, ordered by increasing mean (0 = darkest)
  std::vector<double> means;   // c_k, the mean intensity of label k's voxels, increasing
                               // over populated labels; an empty label (placed last)
                               // keeps its last estimate
  int sweeps = 0;              // ICM sweeps performed
  bool converged = false;      // the last sweep changed no label (else maxSweeps was hit)
  double energy = 0.0;         // E(labels, means) at the end
  std::vector<double> energyHistory;  // E after initialisation, then after each sweep and
                                      // its mean update: sweeps + 1 values, non-increasing
};

// E(labels, means) as defined above, accumulated in double precision.
//   labels  same geometry as image (ParameterError), values < means.size() (InputError)
//   beta    >= 0 and finite (ParameterError)
// O(#voxels).
double pottsEnergy(const FloatVolume& image, const LabelVolume& labels, const std::vector<double>& means,
                   double beta);

// Minimises E by ICM.
// Start: labels = gaussianOtsuLabels(image, phases, 1 voxel), means = their class means
// of the unsmoothed image. Sweep: every voxel in turn takes the label minimising its data
// term plus beta * (its neighbours with another label), with the means fixed; it keeps
// its label unless another one is strictly better (ties: the lowest label). After every
// sweep the means are re-estimated. Stops after a sweep that changes no label, or after
// maxSweeps sweeps.
//
// Sweep order is red-black (checkerboard by the parity of i + j + k): all even voxels,
// then all odd ones. The 6-neighbourhood is bipartite in that colouring, so voxels of one
// colour do not interact; each half-sweep is then an exact simultaneous update whose result
// does not depend on the visiting order, which removes the directional bias of a raster
// (index-order) sweep and keeps the method deterministic. Both label updates (each
// change strictly lowers E by its local gain) and mean updates (the class mean minimises
// the data term) never increase E, so energyHistory is monotone.
//   image      intensities (in [0,1] for the initialisation), non-empty and finite (InputError)
//   phases     number of labels N in [2, 255] (ParameterError)
//   beta       >= 0 and finite (ParameterError); 0 gives nearest-mean (k-means-like) labels
//   maxSweeps  >= 1 (ParameterError)
// Cost: O(#voxels * N) per sweep with flat arrays and no allocation inside the sweep.
PottsResult pottsIcmLabels(const FloatVolume& image, int phases, double beta, int maxSweeps = 30);

// The benchmarks' "best Potts": pottsIcmLabels at each beta of `betas`, the one whose
// labels agree best with `truth` kept (ties: the earlier beta).
struct BestPotts {
  LabelVolume labels;
  double beta = 0.0;
  double correct = 0.0;      // correctVoxelFraction(labels, truth), in [0, 1]
  double seconds = 0.0;      // the kept run's wall time
  double allSeconds = 0.0;   // all runs together
};
BestPotts bestPottsIcm(const FloatVolume& image, int phases, const LabelVolume& truth,
                       const std::vector<double>& betas = {0.01, 0.02, 0.05, 0.1, 0.2});

}  // namespace dsc::baselines
