#include "dsc/baselines/PottsIcm.h"

#include <chrono>
#include <cmath>
#include <string>
#include <utility>

#include "PhaseCount.h"
#include "dsc/Error.h"
#include "dsc/baselines/GaussianOtsuLabels.h"
#include "dsc/baselines/LabelAgreement.h"
#include "dsc/baselines/LabelOrder.h"
#include "dsc/image/VolumeStatistics.h"

namespace dsc::baselines {
namespace {

void requireBeta(double beta) {
  if (!(std::isfinite(beta) && beta >= 0.0)) throw ParameterError("Potts beta must be >= 0, got " + std::to_string(beta));
}

// c_k <- mean of the image over label k's voxels; an empty label keeps its estimate
// (it has no data term, so any value leaves E unchanged). sum/count are caller-owned
// scratch so that the sweep loop allocates nothing.
void updateMeans(const FloatVolume& image, const LabelVolume& labels, std::vector<double>& means,
                 std::vector<double>& sum, std::vector<std::size_t>& count) {
  std::fill(sum.begin(), sum.end(), 0.0);
  std::fill(count.begin(), count.end(), 0);
  for (std::size_t v = 0; v < image.voxels.size(); ++v) {
    sum[labels.voxels[v]] += image.voxels[v];
    ++count[labels.voxels[v]];
  }
  for (std::size_t k = 0; k < means.size(); ++k) {
    if (count[k] > 0) means[k] = sum[k] / static_cast<double>(count[k]);
  }
}

// One red-black ICM sweep with the means fixed; returns how many labels changed.
// Voxels of one colour have all their 6 neighbours in the other colour, so each
// half-sweep reads only labels that it does not write.
std::size_t icmSweep(const FloatVolume& image, LabelVolume& labels, const std::vector<double>& means,
                     double beta) {
  const auto& size = image.geometry.size;
  const int nx = size[0], ny = size[1], nz = size[2];
  const std::size_t sy = static_cast<std::size_t>(nx);
  const std::size_t sz = sy * static_cast<std::size_t>(ny);
  const float* intensity = image.voxels.data();
  unsigned char* label = labels.voxels.data();
  const int phases = static_cast<int>(means.size());
  const double* c = means.data();
  std::size_t changed = 0;
  for (int colour = 0; colour < 2; ++colour) {
    for (int k = 0; k < nz; ++k) {
      for (int j = 0; j < ny; ++j) {
        const int i0 = (j + k + colour) & 1;
        std::size_t v = static_cast<std::size_t>(i0) + sy * static_cast<std::size_t>(j) +
                        sz * static_cast<std::size_t>(k);
        for (int i = i0; i < nx; i += 2, v += 2) {
          unsigned char nb[6];
          int degree = 0;
          if (i > 0) nb[degree++] = label[v - 1];
          if (i + 1 < nx) nb[degree++] = label[v + 1];
          if (j > 0) nb[degree++] = label[v - sy];
          if (j + 1 < ny) nb[degree++] = label[v + sy];
          if (k > 0) nb[degree++] = label[v - sz];
          if (k + 1 < nz) nb[degree++] = label[v + sz];
          const double x = intensity[v];
          // Local energy of label l: (x - c_l)^2 + beta * (neighbours with a label != l).
          auto local = [&](int l) {
            int same = 0;
            for (int q = 0; q < degree; ++q) same += nb[q] == l ? 1 : 0;
            const double d = x - c[l];
            return d * d + beta * static_cast<double>(degree - same);
          };
          const int current = label[v];
          int best = current;
          double bestEnergy = local(current);
          for (int l = 0; l < phases; ++l) {
            if (l == current) continue;
            const double e = local(l);
            if (e < bestEnergy) {  // strict: keep the current label on ties, so ICM terminates
              bestEnergy = e;
              best = l;
            }
          }
          if (best != current) {
            label[v] = static_cast<unsigned char>(best);
            ++changed;
          }
        }
      }
    }
  }
  return changed;
}

}  // namespace

double pottsEnergy(const FloatVolume& image, const LabelVolume& labels, const std::vector<double>& means,
                   double beta) {
  requireBeta(beta);
  if (!(labels.geometry == image.geometry)) throw ParameterError("pottsEnergy: labels and image differ in geometry");
  const std::size_t n = image.geometry.voxelCount();
  if (image.voxels.size() != n || labels.voxels.size() != n) {
    throw InputError("pottsEnergy: voxel array does not match the geometry");
  }
  double data = 0.0;
  for (std::size_t v = 0; v < n; ++v) {
    const unsigned l = labels.voxels[v];
    if (l >= means.size()) throw InputError("pottsEnergy: label " + std::to_string(l) + " has no mean");
    const double d = image.voxels[v] - means[l];
    data += d * d;
  }
  // Each unordered pair once: the +x, +y and +z neighbour of every voxel.
  const auto& size = image.geometry.size;
  const std::size_t sy = static_cast<std::size_t>(size[0]);
  const std::size_t sz = sy * static_cast<std::size_t>(size[1]);
  const unsigned char* L = labels.voxels.data();
  std::size_t cut = 0;
  for (int k = 0; k < size[2]; ++k) {
    for (int j = 0; j < size[1]; ++j) {
      for (int i = 0; i < size[0]; ++i) {
        const std::size_t v = static_cast<std::size_t>(i) + sy * static_cast<std::size_t>(j) +
                              sz * static_cast<std::size_t>(k);
        if (i + 1 < size[0] && L[v] != L[v + 1]) ++cut;
        if (j + 1 < size[1] && L[v] != L[v + sy]) ++cut;
        if (k + 1 < size[2] && L[v] != L[v + sz]) ++cut;
      }
    }
  }
  return data + beta * static_cast<double>(cut);
}

PottsResult pottsIcmLabels(const FloatVolume& image, int phases, double beta, int maxSweeps) {
  detail::requirePhaseCount(phases);
  requireBeta(beta);
  if (maxSweeps < 1) throw ParameterError("Potts ICM needs maxSweeps >= 1, got " + std::to_string(maxSweeps));
  requireFiniteNonEmpty(image, "Potts ICM");

  PottsResult r;
  r.labels = gaussianOtsuLabels(image, phases, 1.0);
  // Until a label is populated its mean is the centre of its evenly spaced slot in
  // [0,1]; the initialisation seldom leaves one empty, and any value is energy-neutral.
  r.means.resize(static_cast<std::size_t>(phases));
  for (int k = 0; k < phases; ++k) r.means[static_cast<std::size_t>(k)] = (k + 0.5) / phases;
  std::vector<double> sum(r.means.size());
  std::vector<std::size_t> count(r.means.size());
  updateMeans(image, r.labels, r.means, sum, count);
  r.energyHistory.reserve(static_cast<std::size_t>(maxSweeps) + 1);
  r.energyHistory.push_back(pottsEnergy(image, r.labels, r.means, beta));

  while (r.sweeps < maxSweeps) {
    const std::size_t changed = icmSweep(image, r.labels, r.means, beta);
    ++r.sweeps;
    updateMeans(image, r.labels, r.means, sum, count);
    r.energyHistory.push_back(pottsEnergy(image, r.labels, r.means, beta));
    if (changed == 0) {
      r.converged = true;
      break;
    }
  }
  r.energy = r.energyHistory.back();

  // ICM may let two means cross; restore "label order = increasing mean". Permuting
  // labels and means together leaves E unchanged.
  const std::vector<int> map = relabelByMean(r.labels, image, phases);
  applyLabelMap(r.labels, map);
  std::vector<double> ordered(r.means.size());
  for (std::size_t k = 0; k < map.size(); ++k) ordered[static_cast<std::size_t>(map[k])] = r.means[k];
  r.means.swap(ordered);
  return r;
}

BestPotts bestPottsIcm(const FloatVolume& image, int phases, const LabelVolume& truth,
                       const std::vector<double>& betas) {
  using Clock = std::chrono::steady_clock;
  BestPotts best;
  best.correct = -1.0;
  for (const double beta : betas) {
    const auto t0 = Clock::now();
    LabelVolume labels = pottsIcmLabels(image, phases, beta).labels;
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    best.allSeconds += seconds;
    const double correct = correctVoxelFraction(labels, truth);
    if (correct > best.correct) {
      best.labels = std::move(labels);
      best.beta = beta;
      best.correct = correct;
      best.seconds = seconds;
    }
  }
  return best;
}

}  // namespace dsc::baselines
