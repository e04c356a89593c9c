// Edge removal (Shewchuk 2002): the m tetrahedra around an interior edge (a, b) are
// replaced by the 2(m - 2) tetrahedra (a, T) and (b, T) over the triangulation T of the
// edge's ring polygon that maximises the worst quality. m = 3 is the 3-2 flip.
#pragma once

#include "dsc/mesh/Complex.h"

namespace dsc {

struct EdgeRemovalParameters {
  int maxRing = 7;  // larger rings are refused (O(m^3) programme, rarely useful)
  // Accept only if the new worst quality beats the old one by this much.
  double minImprovement = 1e-6;
  // A ring of two labels is allowed when its two interface faces are coplanar within
  // this cosine (the reference's 0.995); the chord between them then carries the
  // interface, so each label keeps its region. 0: one label only.
  double flatInterfaceCosine = 0.995;
};

// The best worst quality edge removal could reach, or -1 if it does not apply (edge on
// the box, ring larger than maxRing, ring tetrahedra of more than two labels or of two
// labels around a bent interface).
// seed, if valid, is a tetrahedron containing a and b (saves a search).
double edgeRemovalQuality(const Complex& c, Vertex a, Vertex b,
                          const EdgeRemovalParameters& p = {}, Tet seed = Tet());

// Removes edge (a, b) if the best triangulation improves the worst quality of its ring.
bool removeEdge(Complex& c, Vertex a, Vertex b, const EdgeRemovalParameters& p = {},
                Tet seed = Tet());

}  // namespace dsc
