// Feature-preserving fairing of the interface: bilateral filtering of the interface
// triangles' normals, then vertices moved so that their triangles take the filtered
// normals (Zheng et al., "Bilateral normal filtering for mesh denoising", IEEE TVCG 2011).
//
// Why: at the end of a segmentation every interface vertex sits at the equilibrium of
// the data term over its own ring of triangles, and on a noisy image that equilibrium
// scatters around the true surface (about 0.3 voxel at noise variance 0.1, the estimator's
// own noise). A larger area weight averages it away but rounds creases and shrinks small
// features; the bilateral weights average normals only among triangles that already face
// nearly the same way, so flat and gently curved sheets lose the scatter while creases
// and junctions stay where the data put them.
#pragma once

#include "dsc/mesh/Complex.h"
#include "dsc/mesh/Deform.h"

namespace dsc {

struct InterfaceFairingParameters {
  // Range weight exp(-|n_i - n_j|^2 / (2 normalRange^2)): 0.35 gives a neighbour whose
  // normal is 20 degrees off a weight of 0.61, at 40 degrees 0.15, at 60 degrees 0.017,
  // at 90 degrees 0.0003, so creases sharper than about 60 degrees are not averaged
  // across. > 0.
  double normalRange = 0.35;
  // Spatial weight exp(-|c_i - c_j|^2 / (2 s^2)) on triangle centroids, s = this times the
  // complex's edge length; neighbours are the triangles sharing a vertex (same phase pair).
  // > 0.
  double spatialScale = 1.0;
  // Normal filtering passes. One pass removes the vertex-scale scatter; more passes
  // reach further and start to flatten curved sheets.
  int normalIterations = 1;
  int vertexIterations = 5;      // vertex-update sweeps towards the filtered normals
  double maxDisplacement = 0.5;  // times the edge length: a guard well above the moves
                                 // the filtering asks for, >= 0
  DeformParameters deform;       // how the moves are carried out (quality floor, repair)
  // No fairing move takes a tetrahedron below this quality (nor deform.repair.minQuality),
  // and the repairs during the fairing create none below it either; a vertex whose star
  // already holds a tetrahedron below it moves only where the move lifts it above, else
  // it stays (counted in `unfinished`). A finishing step must not flatten tetrahedra
  // whose four vertices are all on the interface, which the final quality pass cannot
  // mend; the iterations' floor is too low for that, a floor this high costs the
  // interface's accuracy next to nothing.
  // In [0, 1).
  double minQuality = 0.13;
};

struct InterfaceFairingStats {
  long triangles = 0;         // interface triangles filtered
  long movedVertices = 0;     // vertices given a destination
  double meanDisplacement = 0.0;  // of the destinations, length units
  long unfinished = 0;        // vertices the deformation could not take all the way
};

// Fairs every interface of c. Only sheet vertices move: interface vertices with a single
// phase pair around them, not on the box, not on a junction and not on an interface
// triangle that touches one; junction lines and their ring, box contacts and every label
// stay as they are. Moves go through deform(), so every
// tetrahedron stays positive above the repair's quality floor. Triangles of (nearly) zero
// area take no part. Deterministic. Work: one pass over the tetrahedra and one over the
// vertices, then O(interface triangles) per filtering pass and per sweep; memory
// O(vertex capacity). Throws ParameterError for bad parameters; labels may be any value.
InterfaceFairingStats fairInterface(Complex& c, const InterfaceFairingParameters& p = {});

// Throws ParameterError unless normalRange, spatialScale > 0, the iteration counts >= 0 and
// maxDisplacement >= 0 (fairInterface checks this first; callers may check earlier).
void checkFairingParameters(const InterfaceFairingParameters& p);

}  // namespace dsc
