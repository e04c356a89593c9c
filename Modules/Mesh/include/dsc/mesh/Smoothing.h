// Smoothing of vertices that are not on the interface: the interface, and so the
// segmentation, is untouched; only the shape of the tetrahedra around it improves.
#pragma once

#include "dsc/mesh/Complex.h"

namespace dsc {

// Moves a non-interface vertex towards the centroid of its neighbours (box vertices
// within their box planes, corners never), backing off by halves, and keeps the move
// only if the worst quality of its star does not get worse. Returns true if it moved.
// O(|star(v)|) per trial.
bool smoothVertex(Complex& c, Vertex v);

// Moves an interface vertex (not a junction, not on the box) within the tangent plane
// of its interface towards the centroid of its interface neighbours, by at most
// maxStep * L, keeping the move only if the worst quality of its star improves. The
// interface moves off its old surface only by the curvature times the step squared.
bool smoothInterfaceVertexTangentially(Complex& c, Vertex v, double maxStep = 0.2);

}  // namespace dsc
