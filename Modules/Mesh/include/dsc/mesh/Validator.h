// The one validator of a complex: geometry, combinatorics, tiling of the box and every
// piece of derived state, recomputed from scratch. Tests run it after every operation.
#pragma once

#include <string>
#include <vector>

#include "dsc/mesh/Complex.h"

namespace dsc {

struct ValidationParameters {
  double degenerateQuality = 0.02;   // every tetrahedron's volume-length quality above this
  double volumeTolerance = 1e-9;     // |sum of volumes - box volume| / box volume
  int maxReported = 20;              // violations listed in full; the rest only counted
};

struct ValidationReport {
  std::vector<std::string> violations;  // empty means valid
  long violationCount = 0;
  double minQuality = 0.0;
  double volumeSum = 0.0;
  bool ok() const { return violationCount == 0; }
  std::string summary() const;  // one line per listed violation
};

// O(n log n). Checks: every live tetrahedron positive with quality above the bound and
// four distinct live vertices; face neighbours symmetric and matching the shared face
// (recomputed by sorting all faces); no face in more than two tetrahedra; faces without
// a neighbour lie on a box plane; volumes sum to the box volume; every live vertex used,
// its star one face-connected piece (no pinched vertex),
// its incident tetrahedron contains it, its box mask matches its position and its
// flags match computeVertexFlags(); box vertices lie inside the box.
ValidationReport validateComplex(const Complex& c, const ValidationParameters& p = {});

}  // namespace dsc
