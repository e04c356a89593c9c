#include "dsc/phantom/DefaultPhantom.h"

#include <algorithm>

namespace dsc {
namespace {

constexpr int kShapeCount = 7;
// kPhases[N-2][s]: phase of shape s for N phases.
constexpr int kPhases[7][kShapeCount] = {
    {1, 0, 1, 1, 1, 1, 0},  // N = 2
    {1, 2, 2, 1, 1, 2, 2},  // N = 3
    {1, 2, 3, 1, 2, 3, 3},  // N = 4
    {1, 2, 3, 4, 1, 2, 3},  // N = 5
    {1, 2, 3, 4, 5, 3, 5},  // N = 6
    {1, 2, 3, 4, 5, 6, 2},  // N = 7
    {1, 2, 3, 4, 5, 6, 7},  // N = 8
};

}  // namespace

Phantom makeDefaultPhantom(const PhantomParameters& p) {
  validate(p);
  Point3 extent{};
  for (int a = 0; a < 3; ++a) extent[a] = p.size[a] * p.spacing[a];
  const double L = std::min({extent[0], extent[1], extent[2]});
  // Local coordinates of voxel (i,j,k)'s centre are (i sx, j sy, k sz); the volume spans
  // [-s/2, extent - s/2] along each axis.
  auto at = [&](double fx, double fy, double fz) {
    return Point3{fx * extent[0] - 0.5 * p.spacing[0], fy * extent[1] - 0.5 * p.spacing[1],
                  fz * extent[2] - 0.5 * p.spacing[2]};
  };

  const Cuboid block{at(0.30, 0.50, 0.42), {0.22 * L, 0.40 * L, 0.30 * L}};
  const Ball inner{block.centre, 0.14 * L};
  const double r2 = 0.16 * L;
  Ball side{at(0.0, 0.30, 0.42), r2};
  side.centre[0] = block.centre[0] + block.halfSize[0] + 0.6 * r2;  // cuts into the +x face
  const Torus torus{at(0.74, 0.72, 0.40), {0.0, 0.0, 1.0}, 0.13 * L, 0.05 * L};
  Cuboid cap{at(0.0, 0.22, 0.42), {0.10 * L, 0.10 * L, 0.10 * L}};
  cap.centre[0] = side.centre[0] + 0.55 * r2 + 0.5 * cap.halfSize[0];  // overlaps ball 2
  Cuboid slab{block.centre, {0.24 * L, 0.30 * L, 0.02 * L}};
  slab.centre[0] = block.centre[0] - 0.04 * L;  // sticks out of the block's -x face
  const Ball notch{torus.centre, 0.10 * L};     // cuts the torus's inner rim

  const Shape shapes[kShapeCount] = {block, inner, side, torus, cap, slab, notch};
  Phantom phantom(p.origin, p.direction, p.phases);
  for (int s = 0; s < kShapeCount; ++s) phantom.addShape(shapes[s], kPhases[p.phases - 2][s]);
  return phantom;
}

}  // namespace dsc
