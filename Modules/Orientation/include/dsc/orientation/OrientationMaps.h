// Probability maps of fibre orientation: one map per fibre direction (and one for the
// matrix, when asked), summing to 1 in every voxel, for the segmentation's probability
// model. Fibres of one grey value in bundles of different directions become phases.
//
// The membership of a voxel to direction u_k is a softmax of a distance d_k
// (OrientationMembership below: by default d_k = a (1 - (u_k . v)^2) on the voxel's own
// fibre direction v and its anisotropy a = 1 - lambda_1 / lambda_2), averaged over the
// fibres around the voxel (OrientationParameters::averagingMm; flattened to the plane of
// the directions where they share one, planeAlongMm):
//   P_k = exp(-(d_k - min_j d_j) / T) / sum_j exp(-(d_j - min_j d_j) / T)
// with the temperature T. An isotropic neighbourhood (resin, noise) has the same d_k for
// every k and shares its membership evenly; a voxel without any gradient gets 1/K each.
// With a matrix phase of probability M (below), the fibre maps are (1 - M) P_k.
//
// The matrix (resin) phase:
//   Intensity   from the grey value g smoothed at matrixScaleMm: the resin is darker.
//               M = 1 / (1 + exp((g - t) / w)), t the midpoint of the resin level (the
//               darker of the image's two classes) and the fibre-rich level (the brighter
//               of the smoothed image's two), w = (fibre level - resin level) / 8.
//   Anisotropy  from the weakness of the orientation: M = lambda_1 / lambda_2 (the two
//               smallest eigenvalues of S), 1 where there is no preferred direction.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "dsc/image/Volume.h"

namespace dsc {

enum class MatrixPhase { None, Intensity, Anisotropy };

// The most fibre directions one set of maps holds (OrientationParameters::classes).
inline constexpr int kMaxOrientationClasses = 9;

// The default of the averaging scales (OrientationParameters::averagingMm, planeAlongMm,
// planeAcrossMm): 4, 12 and 2 voxel lengths (the smallest spacing).
inline constexpr double kDefaultAveraging = -1.0;

// The rule called `name`: "none", "intensity" or "anisotropy" (the spelling of the
// command line, the Slicer panel and Python). ParameterError naming the choices otherwise.
MatrixPhase matrixPhaseNamed(const std::string& name);

enum class OrientationMembership {
  Direction,  // on the voxel's own fibre direction v: d_k = a (1 - (u_k . v)^2)
  Tensor,     // on the tensor's energy along u_k: d_k = u_k^T S u_k / trace S
};

struct OrientationParameters {
  // The fibre directions, unit or not, either sign, in physical (LPS) coordinates. Empty:
  // `classes` directions are found from the data (below).
  std::vector<std::array<double, 3>> directions;
  // K, 1..9, when `directions` is empty. The directions found: the K strongest peaks
  // (at least 25 degrees apart) of the histogram of the voxels' fibre directions
  // weighted by their anisotropy, refined by k-means on the tensors (each voxel to the
  // direction of least d_k, each direction the smallest eigenvector of its voxels'
  // summed S / trace S), and sorted by their angle in the plane of the image's first two
  // axes counted from -22.5 degrees (a 0/45/90/-45 lay-up comes in that order).
  int classes = 0;
  double sigmaMm = 0.0;      // gradient scale; 0: one voxel length (the smallest spacing)
  double rhoMm = 0.0;        // integration scale, about the fibre spacing; 0: three voxel lengths
  OrientationMembership membership = OrientationMembership::Direction;
  double temperature = 0.05; // T of the membership, > 0; smaller is harder
  // The costs d_k averaged over a Gaussian neighbourhood of this standard deviation (mm)
  // before the memberships, each voxel weighted by its fibre weight f (1 - the matrix
  // probability; 1 without a matrix phase): d_k <- G * (f d_k) / G * f. A voxel whose
  // tensor has no clear direction (tow interiors where the fibres are not resolved) has
  // small costs for every direction, so the fibres of clear direction around it decide.
  // Larger than rho: rho resolves the fibres, this spans a bundle's weak parts. 0: off;
  // kDefaultAveraging: four voxel lengths.
  double averagingMm = kDefaultAveraging;
  // Where the directions lie in one plane (two always do; the plies of a laminate, the
  // tows of a 2D weave), bundles of one direction are sheets stacked across that plane,
  // and the averaging is flattened to it: planeAlongMm within the plane, planeAcrossMm
  // across it (PlanarGaussian.h), instead of averagingMm every way. A tow voxel then
  // takes the direction of its own sheet from far along it without reaching into the
  // sheet of the crossing tows above or below. The plane is the one normal to the least
  // spread of the directions (the smallest eigenvector of sum_k u_k u_k^T), used when
  // every direction is within 20 degrees of it and two are at least 20 degrees apart;
  // averagingMm then only turns the average on (any value > 0). planeAlongMm 0:
  // averagingMm everywhere; kDefaultAveraging: 12 and 2 voxel lengths. Both ignored when
  // averagingMm is 0, the across scale when planeAlongMm is 0.
  double planeAlongMm = kDefaultAveraging;
  double planeAcrossMm = kDefaultAveraging;
  int kmeansRounds = 10;     // refinement rounds of found directions, 0..100
  MatrixPhase matrix = MatrixPhase::None;
  double matrixScaleMm = 0.0;  // Intensity: smoothing of the grey value; 0: rhoMm / 2
  // Memory the maps may take, in MB (1e6 bytes); 0: what the machine (and the process's
  // cgroup) has available. Maps that would need more are refused at once.
  double memoryLimitMB = 0.0;
};

// The memory orientationProbabilityMaps takes beside its input, in bytes: an upper bound
// of its peak (the tensor field and its scratch, or the directions and the maps).
double orientationMemoryBytes(std::size_t voxels, int maps, OrientationMembership membership);

// Throws ParameterError with a one-line message naming the first invalid field (no
// directions and no classes, classes outside 1..9, a zero or non-finite direction, two
// directions less than 1 degree apart, scales or temperature not > 0, an averaging scale
// neither >= 0 nor kDefaultAveraging or not below 10^4 mm, a plane's across scale of 0 or
// above its along scale, rounds outside
// 0..100, a negative or non-finite memory limit).
void validate(const OrientationParameters& parameters);

struct OrientationMaps {
  // The matrix map first (when asked), then one per direction; the image's geometry.
  std::vector<FloatVolume> maps;
  std::vector<std::array<double, 3>> directions;  // unit, LPS, one per fibre map
  int matrixMap = -1;                             // index of the matrix map, or -1
  std::vector<double> fractions;                  // share of voxels whose largest map is each
  double sigmaMm = 0.0, rhoMm = 0.0;              // the scales used
  double averagingMm = 0.0;                       // the isotropic averaging scale; 0: none
                                                  // (where a plane was used, only its sign counts)
  // The plane the averaging was flattened to: its unit normal (LPS) and scales; a zero
  // normal and scales where the averaging was isotropic (or off).
  std::array<double, 3> planeNormal{0.0, 0.0, 0.0};
  double planeAlongMm = 0.0, planeAcrossMm = 0.0;
};

// The scales the maps use on an image of `geometry`: the parameters' own, or their
// defaults in voxel lengths of the smallest spacing (sigma 1, rho 3, averaging 4, in a
// plane 12 along and 2 across; planeAlongMm 0 where the parameters turn the plane off),
// and the intensity matrix rule's smoothing of the grey value (default rho / 2).
struct OrientationScales {
  double sigmaMm = 0.0, rhoMm = 0.0, averagingMm = 0.0;
  double planeAlongMm = 0.0, planeAcrossMm = 0.0;
  double matrixMm = 0.0;
};
OrientationScales orientationScales(const OrientationParameters& parameters, const ImageGeometry& geometry);

// The maps of `image` (any intensity range). Throws ParameterError (validate), InputError
// for an empty image, one of fewer than 4 voxels along an axis (a slice), a non-finite
// voxel or an image without gradient (constant), and
// InputError when the data hold fewer distinct directions than `classes` asks (naming
// how many were found), ParameterError when the maps would need more memory than the
// limit (naming both) or, once the defaults are resolved (orientationScales), a plane's
// across scale above its along scale. Deterministic for any thread count. Memory while it runs: about
// 48 bytes per voxel for the tensor field and its scratch (StructureTensor.h), then 40
// (tensors and each voxel's direction) plus 4 per map; the costs' averaging runs after
// those 40 are freed and takes 12.
// progress, when given, receives the fraction done (rising, 0..1) after each step of the
// work (the tensor's convolutions, the directions, the maps), on the calling thread; it
// may throw to stop the computation (the ITK filter's abort does).
OrientationMaps orientationProbabilityMaps(const FloatVolume& image, const OrientationParameters& parameters,
                                           const std::function<void(double)>& progress = {});

// The LPS direction at `degrees` in the plane of the image's first two axes, from the
// first toward the second: cos(a) D e_i + sin(a) D e_j.
std::array<double, 3> inPlaneDirection(double degrees, const ImageGeometry& geometry);

// The angle in degrees between two axes (directions of either sign), in [0, 90].
double axialAngleDegrees(const std::array<double, 3>& a, const std::array<double, 3>& b);

// A direction as text: "angle A deg in the i-j plane" when it lies within 1 degree of
// that plane of the image's first two axes (A from the first toward the second, in
// (-90, 90]), else its LPS components.
std::string describeDirection(const std::array<double, 3>& lps, const ImageGeometry& geometry);

}  // namespace dsc
