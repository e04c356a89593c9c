#include "dsc/phantom/ElectrodePhantom.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace dsc {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kParticleFraction = 0.45;  // target of the cores' summed volume
constexpr std::uint64_t kLayoutSeed = 20261217;

}  // namespace

Phantom makeElectrodePhantom(const PhantomParameters& p) {
  validate(p);
  Point3 extent{};
  for (int a = 0; a < 3; ++a) extent[a] = p.size[a] * p.spacing[a];
  const double voxel = std::min({p.spacing[0], p.spacing[1], p.spacing[2]});
  const double boxVolume = extent[0] * extent[1] * extent[2];

  std::mt19937_64 engine(kLayoutSeed);
  // Our own uniform mapping: std::uniform_real_distribution is implementation-defined.
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(engine() >> 11) * (1.0 / 9007199254740992.0);
  };
  struct Particle {
    Point3 centre;
    double radius, coating;
  };
  std::vector<Particle> particles;
  double volume = 0.0;
  // Random sequential addition; the target is above the jamming density of hard balls,
  // hence the overlaps and a bound on the attempts.
  for (int attempt = 0; attempt < 200000 && volume < kParticleFraction * boxVolume; ++attempt) {
    Particle q;
    q.radius = uniform(6.4, 10.2) * voxel;
    q.coating = uniform(0.7, 1.5) * voxel;
    for (int a = 0; a < 3; ++a) q.centre[a] = uniform(0.0, extent[a]) - 0.5 * p.spacing[a];
    bool free = true;
    for (const Particle& o : particles) {
      double d2 = 0.0;
      for (int a = 0; a < 3; ++a) d2 += (q.centre[a] - o.centre[a]) * (q.centre[a] - o.centre[a]);
      const double minimum = 0.85 * (q.radius + o.radius);
      if (d2 < minimum * minimum) {
        free = false;
        break;
      }
    }
    if (!free) continue;
    particles.push_back(q);
    volume += 4.0 / 3.0 * kPi * q.radius * q.radius * q.radius;
  }
  Phantom phantom(p.origin, p.direction, 3);
  for (const Particle& q : particles) phantom.addShape(Ball{q.centre, q.radius + q.coating}, 2);
  for (const Particle& q : particles) phantom.addShape(Ball{q.centre, q.radius}, 1);
  return phantom;
}

}  // namespace dsc
