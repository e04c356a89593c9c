#include "dsc/mesh/EdgeSplit.h"

namespace dsc {

Vertex splitEdge(Complex& c, Vertex a, Vertex b, double t, double minQuality) {
  if (!(t > 0.0 && t < 1.0)) return Vertex();
  static thread_local std::vector<Tet> ring;
  static thread_local std::vector<Vertex> ringV;
  if (!c.edgeRing(a, b, ring, ringV)) return Vertex();
  const Vec3 m = c.position(a) + t * (c.position(b) - c.position(a));
  // Each tetrahedron of the ring becomes its half with a replaced by m and its half with
  // b replaced by m; both must keep the quality bound.
  for (Tet r : ring) {
    const auto& tv = c.tetVertices(r);
    const int la = c.localIndex(r, a), lb = c.localIndex(r, b);
    for (int replaced : {la, lb}) {
      Vec3 q[4];
      for (int k = 0; k < 4; ++k) q[k] = k == replaced ? m : c.position(Vertex(tv[k]));
      if (tetQuality(q[0], q[1], q[2], q[3]) <= minQuality) return Vertex();
    }
  }
  const Vertex nv = c.addVertex(m);
  c.bisectRing(ring, a, b, nv);
  // Each old tetrahedron becomes two halves with its label, so the star of every old
  // vertex keeps its labels, their face-connected components and the interface faces
  // around each of its edges: only the new vertex's flags are to compute.
  c.updateVertexFlags(nv);
  return nv;
}

}  // namespace dsc
