// The engine alone: one deform() of every interface vertex by 0.3 edge lengths on a
// 100^3 box at edge length 3, the mesh quality after each call, and memory per tetrahedron.
// Usage: DSCDeformBenchmark [calls=5] [edgeLength=3] [size=100]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "BenchmarkSupport.h"
#include "dsc/mesh/Deform.h"
#include "dsc/mesh/Lattice.h"
#include "dsc/mesh/Measures.h"
#include "dsc/mesh/Validator.h"

using namespace dsc;

namespace {


// Area-weighted interface normal at v, oriented from lower to higher label.
Vec3 vertexNormal(const Complex& c, Vertex v, std::vector<Tet>& star) {
  c.star(v, star);
  Vec3 n = Vec3::Zero();
  for (Tet t : star)
    for (int i = 0; i < 4; ++i) {
      if (c.tetVertex(t, i) == v || !c.isInterfaceFace(t, i)) continue;
      if (c.label(t) > c.label(c.neighbour(t, i))) continue;  // each face once, low side
      const auto& tv = c.tetVertices(t);
      const auto& f = kFaceVertex[i];
      n += triangleAreaNormal(c.position(Vertex(tv[f[0]])), c.position(Vertex(tv[f[1]])),
                              c.position(Vertex(tv[f[2]])));
    }
  const double len = n.norm();
  return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

}  // namespace

int main(int argc, char** argv) {
  const int calls = argc > 1 ? std::atoi(argv[1]) : 5;
  const double L = argc > 2 ? std::atof(argv[2]) : 3.0;
  const double size = argc > 3 ? std::atof(argv[3]) : 100.0;
  const long rss0 = bench::peakRssKb();
  const Box box{Vec3::Zero(), Vec3::Constant(size)};
  // Three phases: two balls and a box touching one of them (junction lines exist).
  const Vec3 a = Vec3::Constant(0.35 * size), b = Vec3(0.68, 0.6, 0.5) * size;
  Complex c = buildLatticeComplex(box, L, [&](const Vec3& p) {
    if ((p - a).norm() < 0.22 * size) return Label(1);
    if ((p - b).norm() < 0.2 * size) return Label(2);
    if (p.z() < 0.25 * size && p.x() > 0.45 * size) return Label(2);
    return Label(0);
  });
  std::printf("lattice: %d tetrahedra, %d vertices, L = %g, box %g^3\n", c.tetCount(),
              c.vertexCount(), L, size);
  std::vector<Tet> star;
  for (int k = 0; k < calls; ++k) {
    Destinations d(c);
    long n = 0;
    for (Index vi = 0; vi < c.vertexCapacity(); ++vi) {
      const Vertex v(vi);
      if (!c.isAlive(v) || !c.isInterface(v)) continue;
      d.set(v, c.position(v) + 0.3 * L * vertexNormal(c, v, star));
      ++n;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const DeformStats s = deform(c, d);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const QualityStats q = qualityStats(c);
    const ValidationReport r = validateComplex(c);
    std::printf(
        "call %d: %ld interface vertices, deform %.1f ms, %d sub-steps, %ld moves, %ld "
        "unfinished, collapses %ld, splits %ld, edge removals %ld, face removals %ld, "
        "smoothed %ld | quality min %.3f mean %.3f | dihedral %.1f-%.1f deg | valid %s\n",
        k, n, ms, s.substeps, s.moves, s.unfinished, s.repair.collapses, s.repair.splits,
        s.repair.edgeRemovals, s.repair.faceRemovals, s.repair.smoothed, q.minQuality,
        q.meanQuality, q.minDihedral, q.maxDihedral, r.ok() ? "yes" : "NO");
  }
  const long rss = bench::peakRssKb();
  std::printf("peak memory: %.0f bytes per tetrahedron (%ld kB over a %ld kB baseline)\n",
              1024.0 * (rss - rss0) / c.tetCount(), rss - rss0, rss0);
  return 0;
}
