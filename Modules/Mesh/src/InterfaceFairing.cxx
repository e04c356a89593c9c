#include "dsc/mesh/InterfaceFairing.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "dsc/Error.h"
#include "dsc/Parallel.h"
#include "dsc/mesh/Geometry.h"
#include "dsc/mesh/InterfaceFaces.h"

namespace dsc {
namespace {

// An interface triangle seen from its smaller label, normal pointing into the larger.
struct Triangle {
  std::array<Index, 3> v;
  std::uint64_t pair;  // (smaller label, larger label), 32 bits each
};

std::uint64_t pairKey(Label a, Label b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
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

void checkFairingParameters(const InterfaceFairingParameters& p) {
  if (!(p.normalRange > 0.0) || !(p.spatialScale > 0.0))
    throw ParameterError("interface fairing: normalRange and spatialScale must be positive");
  if (p.normalIterations < 0 || p.vertexIterations < 0)
    throw ParameterError("interface fairing: iteration counts must not be negative");
  if (!(p.maxDisplacement >= 0.0)) throw ParameterError("interface fairing: maxDisplacement must not be negative");
  if (!(p.minQuality >= 0.0 && p.minQuality < 1.0)) throw ParameterError("interface fairing: minQuality must be in [0, 1)");
}

InterfaceFairingStats fairInterface(Complex& c, const InterfaceFairingParameters& p) {
  checkFairingParameters(p);
  InterfaceFairingStats stats;
  // Every loop below writes only its own entries and reads what the loop before wrote,
  // so that it runs on all threads with the serial result.
  constexpr std::size_t kGrain = 4096;
  const std::vector<InterfaceFace> faces = interfaceFaces(c);
  const Index nt = static_cast<Index>(faces.size());
  std::vector<Triangle> tris(faces.size());
  parallelFor(faces.size(), kGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const Tet t(faces[i].tet);
      const auto& tv = c.tetVertices(t);
      const auto& f = kFaceVertex[faces[i].face];
      tris[i] = {{tv[f[0]], tv[f[1]], tv[f[2]]}, pairKey(c.label(t), c.label(c.neighbour(t, faces[i].face)))};
    }
  });
  stats.triangles = nt;
  if (nt == 0) return stats;
  const Index nv = c.vertexCapacity();
  const Incidence inc = incidence(tris, nv);

  // Triangles below this area have no reliable normal: they take no part.
  const double L = c.edgeLength();
  const double tinyArea = 1e-12 * L * L;
  std::vector<Vec3> centroid(nt), normal(nt);
  std::vector<double> area(nt);
  parallelFor(static_cast<std::size_t>(nt), kGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const Vec3& a = c.position(Vertex(tris[i].v[0]));
      const Vec3& b = c.position(Vertex(tris[i].v[1]));
      const Vec3& d = c.position(Vertex(tris[i].v[2]));
      const Vec3 an = triangleAreaNormal(a, b, d);
      area[i] = 0.5 * an.norm();
      normal[i] = area[i] > tinyArea ? Vec3(an.normalized()) : Vec3::Zero();
      centroid[i] = (a + b + d) / 3.0;
    }
  });

  // Bilateral normal filtering over the triangles sharing a vertex with the same pair,
  // each neighbour once, in the order the triangle's vertices list them.
  const double s = p.spatialScale * L;
  const double spatial = 1.0 / (2.0 * s * s);
  const double range = 1.0 / (2.0 * p.normalRange * p.normalRange);
  std::vector<Vec3> filtered(nt);
  for (int pass = 0; pass < p.normalIterations; ++pass) {
    parallelFor(static_cast<std::size_t>(nt), kGrain, [&](std::size_t begin, std::size_t end) {
      static thread_local std::vector<Index> summed;
      for (std::size_t ii = begin; ii < end; ++ii) {
        const Index i = static_cast<Index>(ii);
        if (area[i] <= tinyArea) {
          filtered[i] = normal[i];
          continue;
        }
        summed.clear();
        Vec3 sum = Vec3::Zero();
        for (Index v : tris[i].v)
          for (Index k = inc.begin(v); k < inc.end(v); ++k) {
            const Index j = inc.triangle[k];
            if (tris[j].pair != tris[i].pair || std::find(summed.begin(), summed.end(), j) != summed.end()) continue;
            summed.push_back(j);
            const double w = area[j] * std::exp(-(centroid[i] - centroid[j]).squaredNorm() * spatial -
                                                (normal[i] - normal[j]).squaredNorm() * range);
            sum += w * normal[j];
          }
        const double len = sum.norm();
        filtered[i] = len > 0.0 ? Vec3(sum / len) : normal[i];
      }
    });
    normal.swap(filtered);
  }

  // Sheet vertices: on the interface, no junction, not on the box. (Two phase pairs
  // around a vertex mean three labels in its star, which the complex flags a junction.)
  // Sheets meet at a junction at the angles the data and the area term set there;
  // fairing the ring around a junction vertex would sharpen the wedges between its sheets
  // into slivers the FEM pass cannot mend, and move voxels to the wrong phase. The ring
  // (every vertex of a triangle at a junction vertex) stays.
  const auto onInterface = [&](Index v) { return inc.begin(v) != inc.end(v); };
  const auto nearJunction = [&](Index v) {
    for (Index k = inc.begin(v); k < inc.end(v); ++k)
      for (Index u : tris[inc.triangle[k]].v)
        if (c.isJunction(Vertex(u))) return true;
    return false;
  };
  const std::vector<Index> sheet =
      collectInChunks<Index>(static_cast<std::size_t>(nv), kGrain, [&](std::size_t begin, std::size_t end, std::vector<Index>& out) {
        for (std::size_t vi = begin; vi < end; ++vi) {
          const Index v = static_cast<Index>(vi);
          if (onInterface(v) && !c.isJunction(Vertex(v)) && !c.isBoxVertex(Vertex(v)) && !nearJunction(v))
            out.push_back(v);
        }
      });

  // Vertex update (Jacobi sweeps): each vertex moves by the mean of its triangles'
  // offsets along their filtered normals, x += n n.(c - x), the least-squares fit of the
  // triangles' planes to the filtered normals through their current centroids.
  std::vector<Vec3> x(nv, Vec3::Zero());
  parallelFor(static_cast<std::size_t>(nv), kGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t v = begin; v < end; ++v)
      if (onInterface(static_cast<Index>(v))) x[v] = c.position(Vertex(static_cast<Index>(v)));
  });
  std::vector<Vec3> next(sheet.size());
  for (int sweep = 0; sweep < p.vertexIterations; ++sweep) {
    parallelFor(static_cast<std::size_t>(nt), kGrain, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
        centroid[i] = (x[tris[i].v[0]] + x[tris[i].v[1]] + x[tris[i].v[2]]) / 3.0;
    });
    parallelFor(sheet.size(), kGrain, [&](std::size_t begin, std::size_t end) {
      for (std::size_t k = begin; k < end; ++k) {
        const Index v = sheet[k];
        Vec3 d = Vec3::Zero();
        int used = 0;
        for (Index e = inc.begin(v); e < inc.end(v); ++e) {
          const Index j = inc.triangle[e];
          if (area[j] <= tinyArea) continue;
          d += normal[j] * normal[j].dot(centroid[j] - x[v]);
          ++used;
        }
        next[k] = used ? Vec3(x[v] + d / used) : x[v];
      }
    });
    parallelFor(sheet.size(), kGrain, [&](std::size_t begin, std::size_t end) {
      for (std::size_t k = begin; k < end; ++k) x[sheet[k]] = next[k];
    });
  }

  Destinations dest(c);
  const double cap = p.maxDisplacement * L;
  const double still = p.deform.arrivalTolerance * L;
  double sumMove = 0.0;
  for (const Index v : sheet) {
    Vec3 move = x[v] - c.position(Vertex(v));
    const double len = move.norm();
    if (len <= still || cap <= still) continue;
    if (len > cap) move *= cap / len;
    dest.set(Vertex(v), c.position(Vertex(v)) + move);
    sumMove += std::min(len, cap);
    ++stats.movedVertices;
  }
  if (stats.movedVertices == 0) return stats;
  stats.meanDisplacement = sumMove / static_cast<double>(stats.movedVertices);
  DeformParameters moves = p.deform;
  moves.repair.minQuality = std::max(moves.repair.minQuality, p.minQuality);
  stats.unfinished = deform(c, dest, moves).unfinished;
  return stats;
}

}  // namespace dsc
