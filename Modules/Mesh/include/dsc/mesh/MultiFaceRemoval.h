// Multi-face removal (Shewchuk 2002), the inverse of edge removal: a disc of faces
// sandwiched between two apexes p and q (every face f with tetrahedra (p, f) and (q, f))
// becomes the single edge (p, q) with the disc's boundary as its ring. One face is the
// 2-3 flip.
#pragma once

#include "dsc/mesh/Complex.h"

namespace dsc {

struct MultiFaceRemovalParameters {
  int maxRing = 7;              // the disc grows while its boundary has at most this many
  bool grow = true;             // false: the plain 2-3 flip on the given face
  double minImprovement = 1e-6; // the new worst quality must beat the old one by this
};

// Removes the face opposite local vertex `face` of t, growing the sandwiched disc
// greedily while that raises the new worst quality. Refused on a box face, across an
// interface (the two sides must carry one label), or when it would not improve.
bool removeMultiFace(Complex& c, Tet t, int face, const MultiFaceRemovalParameters& p = {});

// The 2-3 flip: removeMultiFace without growth.
inline bool flip23(Complex& c, Tet t, int face) {
  MultiFaceRemovalParameters p;
  p.grow = false;
  return removeMultiFace(c, t, face, p);
}

}  // namespace dsc
