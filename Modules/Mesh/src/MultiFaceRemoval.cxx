#include "dsc/mesh/MultiFaceRemoval.h"

#include <algorithm>

#include "dsc/mesh/RingTriangulation.h"

namespace dsc {

namespace {

struct DiscFace {
  std::array<Index, 3> v;  // oriented so that its normal points from p towards q
  Tet tp, tq;              // the tetrahedra (p, face) and (q, face)
};

// The disc's boundary as one cycle, oriented like its faces. False if it is not a cycle.
bool boundaryCycle(const std::vector<DiscFace>& disc, std::vector<Index>& ring) {
  static thread_local std::vector<std::pair<Index, Index>> edges, boundary;
  edges.clear();
  boundary.clear();
  for (const DiscFace& f : disc)
    for (int k = 0; k < 3; ++k) edges.emplace_back(f.v[k], f.v[(k + 1) % 3]);
  for (const auto& e : edges)
    if (std::find(edges.begin(), edges.end(), std::make_pair(e.second, e.first)) == edges.end())
      boundary.push_back(e);
  ring.clear();
  if (boundary.empty()) return false;
  ring.push_back(boundary[0].first);
  Index at = boundary[0].second;
  while (at != ring[0]) {
    if (ring.size() > boundary.size()) return false;
    ring.push_back(at);
    auto it = std::find_if(boundary.begin(), boundary.end(),
                           [at](const std::pair<Index, Index>& e) { return e.first == at; });
    if (it == boundary.end()) return false;
    at = it->second;
  }
  return ring.size() == boundary.size();
}

double ringQuality(const Complex& c, Vertex p, Vertex q, const std::vector<Index>& ring) {
  double worst = 1.0;
  forEachTetAroundEdge(p.idx(), q.idx(), ring.data(), ring.size(), [&](const std::array<Index, 4>& v) {
    worst = std::min(worst, tetQuality(c.position(Vertex(v[0])), c.position(Vertex(v[1])),
                                       c.position(Vertex(v[2])), c.position(Vertex(v[3]))));
  });
  return worst;
}

Index otherVertex(const Complex& c, Tet t, Index a, Index b, Index d) {
  for (Index w : c.tetVertices(t))
    if (w != a && w != b && w != d) return w;
  return kNoIndex;
}

}  // namespace

bool removeMultiFace(Complex& c, Tet t, int face, const MultiFaceRemovalParameters& par) {
  const Tet n = c.neighbour(t, face);
  if (!n.isValid() || c.label(n) != c.label(t)) return false;
  const Label label = c.label(t);
  const auto& tv = c.tetVertices(t);
  const Vertex p(tv[face]);
  const auto& fv = kFaceVertex[face];
  DiscFace f0{{tv[fv[0]], tv[fv[1]], tv[fv[2]]}, t, n};
  const Vertex q(otherVertex(c, n, f0.v[0], f0.v[1], f0.v[2]));

  static thread_local std::vector<DiscFace> disc, trial;
  static thread_local std::vector<Index> ring, trialRing;
  disc.assign(1, f0);
  if (!boundaryCycle(disc, ring)) return false;
  double quality = ringQuality(c, p, q, ring);

  while (par.grow && static_cast<int>(ring.size()) < par.maxRing) {
    // Candidates: across each boundary edge (x -> y) of a disc face (x, y, z), the faces
    // (y, x, w) whose two tetrahedra (p, y, x, w) and (q, y, x, w) exist.
    double bestQuality = quality;
    DiscFace bestFace{};
    bool found = false;
    for (const DiscFace& f : disc)
      for (int k = 0; k < 3; ++k) {
        const Index x = f.v[k], y = f.v[(k + 1) % 3], z = f.v[(k + 2) % 3];
        const auto xi = std::find(ring.begin(), ring.end(), x);
        if (xi == ring.end() || ring[(xi - ring.begin() + 1) % ring.size()] != y) continue;
        const Tet np = c.neighbour(f.tp, c.localIndex(f.tp, Vertex(z)));
        const Tet nq = c.neighbour(f.tq, c.localIndex(f.tq, Vertex(z)));
        if (!np.isValid() || !nq.isValid() || c.label(np) != label || c.label(nq) != label)
          continue;
        const Index w = otherVertex(c, np, p.idx(), x, y);
        if (w != otherVertex(c, nq, q.idx(), x, y)) continue;
        if (std::find(ring.begin(), ring.end(), w) != ring.end()) continue;  // keep a disc
        bool inDisc = false;
        for (const DiscFace& g : disc) inDisc |= g.tp == np;
        if (inDisc) continue;
        trial = disc;
        trial.push_back({{y, x, w}, np, nq});
        if (!boundaryCycle(trial, trialRing)) continue;
        const double qt = ringQuality(c, p, q, trialRing);
        if (qt > bestQuality) {
          bestQuality = qt;
          bestFace = trial.back();
          found = true;
        }
      }
    if (!found) break;
    disc.push_back(bestFace);
    boundaryCycle(disc, ring);
    quality = bestQuality;
  }

  double worstOld = 1.0;
  static thread_local std::vector<Tet> old;
  old.clear();
  for (const DiscFace& f : disc) {
    old.push_back(f.tp);
    old.push_back(f.tq);
    worstOld = std::min({worstOld, c.quality(f.tp), c.quality(f.tq)});
  }
  if (!(quality > worstOld + par.minImprovement) || quality <= 0.0) return false;
  if (c.findTetWithEdge(p, q).isValid()) return false;  // pq exists already
  static thread_local std::vector<TetSpec> fresh;
  fresh.clear();
  forEachTetAroundEdge(p.idx(), q.idx(), ring.data(), ring.size(),
                       [&](const std::array<Index, 4>& v) { fresh.push_back({v, label}); });
  c.replaceTets(old, fresh, nullptr, Complex::FlagUpdate::None);  // one label, same vertices
  return true;
}

}  // namespace dsc
