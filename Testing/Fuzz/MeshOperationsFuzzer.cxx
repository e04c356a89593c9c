// Fuzz target: the DSC engine. The bytes label a small lattice and then drive a sequence
// of mesh operations (vertex moves, splits, collapses, edge and multi-face removals,
// smoothing, coarsening, relabelling, compaction); the validator runs after each one and
// any violation is a finding. The operations may refuse; they must never break the mesh.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "dsc/mesh/Coarsening.h"
#include "dsc/mesh/Deform.h"
#include "dsc/mesh/EdgeCollapse.h"
#include "dsc/mesh/EdgeRemoval.h"
#include "dsc/mesh/EdgeSplit.h"
#include "dsc/mesh/Lattice.h"
#include "dsc/mesh/MultiFaceRemoval.h"
#include "dsc/mesh/Repair.h"
#include "dsc/mesh/Smoothing.h"
#include "dsc/mesh/Validator.h"

namespace {

using namespace dsc;

// Reads the input a byte at a time; zeros once it runs out.
struct Bytes {
  const std::uint8_t* data;
  std::size_t size, at = 0;
  bool done() const { return at >= size; }
  unsigned next() { return at < size ? data[at++] : 0u; }
  unsigned next16() { return next() | (next() << 8); }
  double unit() { return (static_cast<double>(next()) - 127.5) / 127.5; }  // [-1, 1]
};

void requireValid(const Complex& c, const char* after) {
  const ValidationReport r = validateComplex(c);
  if (!r.violations.empty()) {
    std::fprintf(stderr, "invalid complex after %s:\n%s\n", after, r.summary().c_str());
    std::abort();
  }
}

Tet pickTet(const Complex& c, Bytes& b) {
  const Index n = c.tetCapacity();
  for (int tries = 0; tries < 8; ++tries) {
    const Tet t(static_cast<Index>(b.next16() % static_cast<unsigned>(n)));
    if (c.isAlive(t)) return t;
  }
  return Tet();
}

// An edge (a, b) of a live tetrahedron, or false.
bool pickEdge(const Complex& c, Bytes& b, Vertex& u, Vertex& v) {
  const Tet t = pickTet(c, b);
  if (!t.isValid()) return false;
  static const int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  const int e = static_cast<int>(b.next() % 6);
  u = c.tetVertex(t, kEdges[e][0]);
  v = c.tetVertex(t, kEdges[e][1]);
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes b{data, size};
  // Up to three phases on a 4x4x4-cell lattice of the unit box, the labels from the input.
  const unsigned phases = 1 + b.next() % 3;
  std::uint8_t cells[64];
  for (std::uint8_t& l : cells) l = static_cast<std::uint8_t>(b.next() % phases);
  const double L = 0.25;
  Complex c = buildLatticeComplex(Box{}, L, [&](const Vec3& p) {
    auto cell = [](double x) { return std::min(3, std::max(0, static_cast<int>(x * 4.0))); };
    return Label(cells[cell(p.x()) + 4 * cell(p.y()) + 16 * cell(p.z())]);
  });
  requireValid(c, "the lattice");
  for (int op = 0; op < 64 && !b.done(); ++op) {
    Vertex u, v;
    switch (b.next() % 10) {
      case 0: {  // move some interface vertices up to 2 L
        Destinations d(c);
        const unsigned stride = 1 + b.next() % 8;
        for (Index i = b.next() % stride; i < c.vertexCapacity(); i += stride) {
          const Vertex w(i);
          if (c.isAlive(w) && c.isInterface(w)) d.set(w, c.position(w) + 2.0 * L * Vec3(b.unit(), b.unit(), b.unit()));
        }
        deform(c, d);
        requireValid(c, "deform");
        break;
      }
      case 1:
        if (pickEdge(c, b, u, v)) splitEdge(c, u, v, 0.05 + 0.9 * (b.next() / 255.0));
        requireValid(c, "splitEdge");
        break;
      case 2:
        if (pickEdge(c, b, u, v)) {
          CollapseParameters p;
          p.preserveInterface = b.next() % 2 == 0;
          collapseEdgeBest(c, u, v, p);
        }
        requireValid(c, "collapseEdgeBest");
        break;
      case 3:
        if (pickEdge(c, b, u, v)) removeEdge(c, u, v);
        requireValid(c, "removeEdge");
        break;
      case 4: {
        const Tet t = pickTet(c, b);
        if (t.isValid()) removeMultiFace(c, t, static_cast<int>(b.next() % 4));
        requireValid(c, "removeMultiFace");
        break;
      }
      case 5:
        if (pickEdge(c, b, u, v)) {
          if (b.next() % 2) smoothVertex(c, u);
          else smoothInterfaceVertexTangentially(c, u);
        }
        requireValid(c, "smoothing");
        break;
      case 6:
        coarsen(c);
        requireValid(c, "coarsen");
        break;
      case 7: {
        const Tet t = pickTet(c, b);
        if (t.isValid()) c.setLabel(t, Label(b.next() % phases));
        requireValid(c, "setLabel");
        break;
      }
      case 8:
        c.compact(b.next() % 2 ? Complex::Order::Spatial : Complex::Order::Index);
        requireValid(c, "compact");
        break;
      default:
        improveQuality(c, 1);
        requireValid(c, "improveQuality");
        break;
    }
  }
  return 0;
}
