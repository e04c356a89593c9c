// Edge collapse (u, v) -> v at a chosen position: the operation that removes degenerate
// elements, coarsens the mesh and, by removing thin layers, changes topology.
#pragma once

#include "dsc/mesh/Complex.h"

namespace dsc {

struct CollapseParameters {
  // Every tetrahedron of the new star of v must reach this volume-length quality.
  double minQuality = 0.02;
  // Keep the interface: u may be an interface vertex only if it is not a junction, its
  // interface is flat (all interface normals around u within flatCosine of each other),
  // uv is an interface edge with exactly two interface faces and v stays where it is.
  // Off, the collapse may change the interface; that is how topology changes.
  bool preserveInterface = true;
  double flatCosine = 0.995;
  // With preserveInterface: the smallest angle (radians) allowed in the new interface
  // triangles (0 = no check).
  double minInterfaceAngleRadians = 0.0;
};

// Combinatorial legality: the link condition Lk(u) ∩ Lk(v) = Lk(uv) in the complex
// closed by a virtual vertex joined to the box boundary. Precondition: uv is an edge.
// O(|star(u)| + |star(v)|) up to a log factor.
bool isCollapseLinkConditionOk(const Complex& c, Vertex u, Vertex v);

// Box constraints: may u and v meet at `at`? A corner never moves, a box-edge vertex
// stays on its edge, a box-face vertex on its face.
bool isCollapsePositionAllowed(const Complex& c, Vertex u, Vertex v, const Vec3& at);

// All checks (link condition, box, interface rules, geometry) for collapsing u into v
// with v placed at `at`. Returns the worst quality of the new star, or -1 if refused.
double collapseQuality(const Complex& c, Vertex u, Vertex v, const Vec3& at,
                       const CollapseParameters& p);

// Collapses u into v, v moving to `at`, if collapseQuality() accepts it. u is removed;
// the tetrahedra that contained both vanish, the others keep their labels.
bool collapseEdge(Complex& c, Vertex u, Vertex v, const Vec3& at, const CollapseParameters& p);

// Tries both directions and the positions u, v and the midpoint; applies the accepted
// one with the best worst quality. Returns the surviving vertex, or invalid if none.
Vertex collapseEdgeBest(Complex& c, Vertex a, Vertex b, const CollapseParameters& p);

}  // namespace dsc
