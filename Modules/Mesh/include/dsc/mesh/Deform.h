// One DSC deformation call: interface vertices move towards their destinations as far as
// their stars allow, the complex is repaired, and this repeats until every vertex has
// arrived or a sub-step cap. Topology changes happen inside the repair.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "dsc/HugePages.h"
#include "dsc/mesh/Complex.h"
#include "dsc/mesh/Repair.h"

namespace dsc {

// Destinations as a vertex attribute: target[v] is used where active[v] is set.
// deform() clears active[v] when v arrives, dies or stops being an interface vertex,
// and grows both arrays with the complex.
struct Destinations {
  std::vector<Vec3> target;
  std::vector<unsigned char> active;

  explicit Destinations(const Complex& c) {  // a fresh one per iteration: on huge pages
    reserveOnHugePages(target, static_cast<std::size_t>(c.vertexCapacity()));
    target.assign(static_cast<std::size_t>(c.vertexCapacity()), Vec3::Zero());
    active.assign(static_cast<std::size_t>(c.vertexCapacity()), 0);
  }
  void set(Vertex v, const Vec3& p) {
    target[v.idx()] = p;
    active[v.idx()] = 1;
  }
  void fit(const Complex& c) {
    target.resize(c.vertexCapacity(), Vec3::Zero());
    active.resize(c.vertexCapacity(), 0);
  }
};

struct DeformParameters {
  int maxSubsteps = 10;        // move-and-repair rounds per call
  double linkFraction = 0.5;   // move at most this fraction of the distance to the link
  double arrivalTolerance = 1e-4;  // times L: a vertex this close has arrived
  bool moveNonInterface = false;   // true: also move active vertices off the interface
  RepairParameters repair;     // repair.minQuality also bounds every move
  // The moves and repairs of a sub-step run in spatial blocks of this side (times L) on
  // all threads, where at least minBlockCandidates vertices move (0: on one thread).
  // The result depends on these, not on the thread count.
  double blockSide = kDefaultBlockSide;
  std::size_t minBlockCandidates = kMinBlockWork;
  // Called after every move-and-repair round, when the complex is valid; returning false
  // ends the call there (a caller's progress display and cancellation on big meshes).
  std::function<bool()> afterSubstep;
};

struct DeformStats {
  int substeps = 0;
  long moves = 0;
  long arrived = 0;
  long unfinished = 0;  // still active after the last sub-step
  long serialMoves = 0;        // moves no block could make (near block borders)
  long serialRepairs = 0;      // vertices and tetrahedra whose repair no block could make
  RepairStats repair;
};

// Moves the active vertices of d. Box vertices move inside their box planes (the
// destination is projected), corners never. Every tetrahedron stays positive with
// quality above repair.minQuality throughout. Work is proportional to the moving part.
DeformStats deform(Complex& c, Destinations& d, const DeformParameters& p = {});

// Largest t in [0, inf) such that moving v by t * dir keeps every star tetrahedron
// positive (infinity when no face of the link is in the way). O(|star(v)|).
double maxStepInStar(const Complex& c, Vertex v, const Vec3& dir);

}  // namespace dsc
