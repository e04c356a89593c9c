#include "dsc/mesh/InterfaceFairing.h"

#include <cmath>
#include <cstdint>
#include <vector>

#include "dsc/mesh/Geometry.h"

namespace dsc {
namespace {

// An interface triangle seen from its smaller label, normal pointing into the larger.
struct Triangle {
  std::array<Index, 3> v;
  std::uint32_t pair;  // smaller label * 256 + larger
};

std::vector<Triangle> interfaceTriangles(const Complex& c) {
  std::vector<Triangle> out;
  for (Index ti = 0; ti < c.tetCapacity(); ++ti) {
    const Tet t(ti);
    if (!c.isAlive(t)) continue;
    for (int i = 0; i < 4; ++i) {
      if (!c.isInterfaceFace(t, i)) continue;
      const Label a = c.label(t), b = c.label(c.neighbour(t, i));
      if (a > b) continue;  // each face once
      const auto& tv = c.tetVertices(t);
      const auto& f = kFaceVertex[i];
      out.push_back({{tv[f[0]], tv[f[1]], tv[f[2]]}, static_cast<std::uint32_t>(a) * 256u + b});
    }
  }
  return out;
}

// Vertex -> incident triangles, as offsets into one flat array (CSR).
struct Incidence {
  std::vector<Index> offset, triangle;
  Index begin(Index v) const { return offset[v]; }
  Index end(Index v) const { return offset[v + 1]; }
};

Incidence incidence(const std::vector<Triangle>& tris, Index vertexCapacity) {
  Incidence inc;
  inc.offset.assign(static_cast<std::size_t>(vertexCapacity) + 1, 0);
  for (const Triangle& t : tris)
    for (Index v : t.v) ++inc.offset[v + 1];
  for (Index v = 0; v < vertexCapacity; ++v) inc.offset[v + 1] += inc.offset[v];
  inc.triangle.resize(static_cast<std::size_t>(inc.offset.back()));
  std::vector<Index> fill(inc.offset.begin(), inc.offset.end() - 1);
  for (Index i = 0; i < static_cast<Index>(tris.size()); ++i)
    for (Index v : tris[i].v) inc.triangle[fill[v]++] = i;
  return inc;
}

}  // namespace

InterfaceFairingStats fairInterface(Complex& c, const InterfaceFairingParameters& p) {
  InterfaceFairingStats stats;
  const std::vector<Triangle> tris = interfaceTriangles(c);
  const Index nt = static_cast<Index>(tris.size());
  stats.triangles = nt;
  if (nt == 0) return stats;
  const Index nv = c.vertexCapacity();
  const Incidence inc = incidence(tris, nv);

  std::vector<Vec3> centroid(nt), normal(nt);
  std::vector<double> area(nt);
  for (Index i = 0; i < nt; ++i) {
    const Vec3& a = c.position(Vertex(tris[i].v[0]));
    const Vec3& b = c.position(Vertex(tris[i].v[1]));
    const Vec3& d = c.position(Vertex(tris[i].v[2]));
    const Vec3 an = triangleAreaNormal(a, b, d);
    area[i] = 0.5 * an.norm();
    normal[i] = area[i] > 0.0 ? Vec3(an.normalized()) : Vec3::Zero();
    centroid[i] = (a + b + d) / 3.0;
  }

  // Bilateral normal filtering over the triangles sharing a vertex with the same pair.
  const double s = p.spatialScale * c.edgeLength();
  const double spatial = 1.0 / (2.0 * s * s);
  const double range = 1.0 / (2.0 * p.normalRange * p.normalRange);
  std::vector<Vec3> filtered(nt);
  std::vector<Index> seen(nt, -1);  // stamp: neighbour j already summed for triangle i
  for (int pass = 0; pass < p.normalIterations; ++pass) {
    for (Index i = 0; i < nt; ++i) {
      Vec3 sum = Vec3::Zero();
      for (Index v : tris[i].v)
        for (Index k = inc.begin(v); k < inc.end(v); ++k) {
          const Index j = inc.triangle[k];
          if (seen[j] == i || tris[j].pair != tris[i].pair) continue;
          seen[j] = i;
          const double w = area[j] * std::exp(-(centroid[i] - centroid[j]).squaredNorm() * spatial -
                                              (normal[i] - normal[j]).squaredNorm() * range);
          sum += w * normal[j];
        }
      const double len = sum.norm();
      filtered[i] = len > 0.0 ? Vec3(sum / len) : normal[i];
    }
    normal.swap(filtered);
    std::fill(seen.begin(), seen.end(), -1);
  }

  // Sheet vertices: one pair around them, no junction, not on the box.
  std::vector<unsigned char> movable(nv, 0);
  std::vector<Vec3> x(nv, Vec3::Zero());
  for (Index v = 0; v < nv; ++v) {
    if (inc.begin(v) == inc.end(v)) continue;
    x[v] = c.position(Vertex(v));
    bool onePair = true;
    for (Index k = inc.begin(v); k < inc.end(v); ++k)
      onePair &= tris[inc.triangle[k]].pair == tris[inc.triangle[inc.begin(v)]].pair;
    movable[v] = onePair && !c.isJunction(Vertex(v)) && !c.isBoxVertex(Vertex(v));
  }
  // Sheets meet at a junction at the angles the data and the area term set there;
  // fairing the ring around a junction vertex sharpens the wedges between its sheets (the
  // FEM pass then found 9.3 degree wedges at 48^3 it could not mend) and moved voxels to
  // the wrong phase. The ring stays.
  std::vector<unsigned char> nearJunction(nv, 0);
  for (Index v = 0; v < nv; ++v)
    if (inc.begin(v) != inc.end(v) && c.isJunction(Vertex(v)))
      for (Index k = inc.begin(v); k < inc.end(v); ++k)
        for (Index u : tris[inc.triangle[k]].v) nearJunction[u] = 1;
  for (Index v = 0; v < nv; ++v)
    if (nearJunction[v]) movable[v] = 0;

  // Vertex update (Jacobi sweeps): each vertex moves by the mean of its triangles'
  // offsets along their filtered normals, x += n n.(c - x), the least-squares fit of the
  // triangles' planes to the filtered normals through their current centroids.
  std::vector<Vec3> next = x;
  for (int sweep = 0; sweep < p.vertexIterations; ++sweep) {
    for (Index i = 0; i < nt; ++i) centroid[i] = (x[tris[i].v[0]] + x[tris[i].v[1]] + x[tris[i].v[2]]) / 3.0;
    for (Index v = 0; v < nv; ++v) {
      if (!movable[v]) continue;
      Vec3 d = Vec3::Zero();
      for (Index k = inc.begin(v); k < inc.end(v); ++k) {
        const Index j = inc.triangle[k];
        d += normal[j] * normal[j].dot(centroid[j] - x[v]);
      }
      next[v] = x[v] + d / static_cast<double>(inc.end(v) - inc.begin(v));
    }
    x.swap(next);
    for (Index v = 0; v < nv; ++v) next[v] = x[v];
  }

  Destinations dest(c);
  const double cap = p.maxDisplacement * c.edgeLength();
  double sumMove = 0.0;
  for (Index v = 0; v < nv; ++v) {
    if (!movable[v]) continue;
    Vec3 move = x[v] - c.position(Vertex(v));
    const double len = move.norm();
    if (len > cap) move *= cap / len;
    if (len == 0.0) continue;
    dest.set(Vertex(v), c.position(Vertex(v)) + move);
    sumMove += std::min(len, cap);
    ++stats.movedVertices;
  }
  if (stats.movedVertices == 0) return stats;
  stats.meanDisplacement = sumMove / static_cast<double>(stats.movedVertices);
  stats.unfinished = deform(c, dest, p.deform).unfinished;
  return stats;
}

}  // namespace dsc
