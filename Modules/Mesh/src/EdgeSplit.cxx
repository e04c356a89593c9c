#include "dsc/mesh/EdgeSplit.h"

namespace dsc {

Vertex splitEdge(Complex& c, Vertex a, Vertex b, double t, double minQuality) {
  if (!(t > 0.0 && t < 1.0)) return Vertex();
  static thread_local std::vector<Tet> ring;
  static thread_local std::vector<Vertex> ringV;
  static thread_local std::vector<TetSpec> fresh;
  if (!c.edgeRing(a, b, ring, ringV)) return Vertex();
  const Vec3 m = c.position(a) + t * (c.position(b) - c.position(a));
  fresh.clear();
  for (Tet r : ring) {
    const auto& tv = c.tetVertices(r);
    const int la = c.localIndex(r, a), lb = c.localIndex(r, b);
    for (int replaced : {la, lb}) {
      TetSpec s{tv, c.label(r)};
      Vec3 q[4];
      for (int k = 0; k < 4; ++k) q[k] = k == replaced ? m : c.position(Vertex(tv[k]));
      if (tetQuality(q[0], q[1], q[2], q[3]) <= minQuality) return Vertex();
      s.v[replaced] = kNoIndex;  // placeholder for the new vertex
      fresh.push_back(s);
    }
  }
  const Vertex nv = c.addVertex(m);
  for (TetSpec& s : fresh)
    for (Index& w : s.v)
      if (w == kNoIndex) w = nv.idx();
  // Each old tetrahedron becomes two halves with its label, so the star of every old
  // vertex keeps its labels, their face-connected components and the interface faces
  // around each of its edges: only the new vertex's flags are to compute.
  c.replaceTets(ring, fresh, nullptr, Complex::FlagUpdate::None);
  c.updateVertexFlags(nv);
  return nv;
}

}  // namespace dsc
