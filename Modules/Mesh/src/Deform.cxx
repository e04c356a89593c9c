#include "dsc/mesh/Deform.h"

#include "dsc/mesh/StarQuality.h"

#include <algorithm>
#include <limits>

namespace dsc {

namespace {

double maxStepAmong(const Complex& c, const std::vector<Tet>& star, Vertex v, const Vec3& dir) {
  double tmax = std::numeric_limits<double>::infinity();
  const Vec3& p = c.position(v);
  for (Tet t : star) {
    const auto& tv = c.tetVertices(t);
    const int lv = c.localIndex(t, v);
    Vec3 q0[4], q1[4];
    for (int k = 0; k < 4; ++k) {
      q0[k] = k == lv ? p : c.position(Vertex(tv[k]));
      q1[k] = k == lv ? Vec3(p + dir) : q0[k];
    }
    // The signed volume is affine in t: V(t) = V0 + t (V1 - V0).
    const double v0 = orient3d(q0[0], q0[1], q0[2], q0[3]);
    const double dv = orient3d(q1[0], q1[1], q1[2], q1[3]) - v0;
    if (dv < 0.0) tmax = std::min(tmax, -v0 / dv);
  }
  return std::max(tmax, 0.0);
}

// Whether an interface edge at v is longer than sqrt(limit2) (limit2 = 0: never).
bool hasLongInterfaceEdge(const Complex& c, const std::vector<Tet>& star, Vertex v, double limit2) {
  if (limit2 <= 0.0 || !c.isInterface(v)) return false;
  const Vec3& p = c.position(v);
  for (Tet t : star)
    for (Index w : c.tetVertices(t))
      if (w != v.idx() && c.isInterface(Vertex(w)) && (c.position(Vertex(w)) - p).squaredNorm() > limit2)
        return true;
  return false;
}

}  // namespace

double maxStepInStar(const Complex& c, Vertex v, const Vec3& dir) {
  static thread_local std::vector<Tet> star;
  c.star(v, star);
  return maxStepAmong(c, star, v, dir);
}

namespace {

// A vertex still on its way, with the direction to its destination (in the box and its
// own box planes) at the start of the sub-step.
struct Candidate {
  Vertex v;
  Vec3 dir;
  double length;
};

enum class Outcome { Moved, MovedCleanly, Blocked };

// One move of k.v towards its destination, as far as its star allows. MovedCleanly: no
// tetrahedron of the star fell below a repair threshold and no interface edge became
// too long, so the star needs no repair.
Outcome moveVertex(Complex& c, const Candidate& k, const std::vector<Tet>& star, const DeformParameters& p,
                   double goodQuality, double longEdge2) {
  const double arrive = p.arrivalTolerance * c.edgeLength();
  const Vec3 pos = c.position(k.v);
  const double t = maxStepAmong(c, star, k.v, k.dir);
  double move = std::min(k.length, p.linkFraction * (t * k.length - arrive));
  if (!(move > 0.0)) return Outcome::Blocked;  // its star needs repair before it can go on
  // Never below the quality floor: back off by halves.
  for (int tries = 0; tries < 6; ++tries, move *= 0.5) {
    const Vec3 at = pos + k.dir * (move / k.length);
    const double worst = worstStarQualityAt(c, star, k.v, at, p.repair.minQuality);
    if (worst > p.repair.minQuality) {
      c.setPosition(k.v, at);
      return worst < goodQuality || hasLongInterfaceEdge(c, star, k.v, longEdge2) ? Outcome::Moved
                                                                                 : Outcome::MovedCleanly;
    }
  }
  return Outcome::Blocked;
}

// What one block (or the serial pass) did in a sub-step.
struct BlockWork {
  std::vector<std::size_t> candidates;  // indices into the sub-step's candidate list
  DeferredRepair given;                 // by an earlier partition
  DeferredRepair left;                  // for a later partition or the serial pass
  long moves = 0;
  RepairStats repair;
};

}  // namespace

DeformStats deform(Complex& c, Destinations& d, const DeformParameters& p) {
  DeformStats s;
  d.fit(c);
  const double L = c.edgeLength();
  const double arrive = p.arrivalTolerance * L;
  const Box& box = c.box();
  const RepairParameters& rp = p.repair;
  const double goodQuality =
      std::max({rp.lowQuality, rp.degenerateQuality, rp.smooth ? rp.smoothBelowQuality : 0.0});
  const double longEdge2 = rp.keepInterface ? 0.0 : rp.longInterfaceEdge * rp.longInterfaceEdge * L * L;
  // Shared with the blocks' threads: not thread_local.
  std::vector<Candidate> candidates;
  std::vector<unsigned char> done;
  std::vector<Vertex> moved, blocked;
  std::vector<Tet> star;
  DeferredRepair deferred;
  std::vector<BlockWork> blocks;
  std::vector<Complex::Arena> arenas;
  BlockPartition partition;

  for (int step = 0; step < p.maxSubsteps; ++step) {
    candidates.clear();
    for (Index vi = 0; vi < static_cast<Index>(d.active.size()); ++vi) {
      if (!d.active[vi]) continue;
      const Vertex v(vi);
      if (vi >= c.vertexCapacity() || !c.isAlive(v) || (!p.moveNonInterface && !c.isInterface(v))) {
        d.active[vi] = 0;
        continue;
      }
      const Vec3& pos = c.position(v);
      // Destination inside the box and on the vertex's own box planes.
      Vec3 target = d.target[vi].cwiseMax(box.lo).cwiseMin(box.hi);
      const std::uint8_t fixed = fixedAxes(c.boxMask(v));
      for (int a = 0; a < 3; ++a)
        if (fixed & (1 << a)) target[a] = pos[a];
      const Vec3 dir = target - pos;
      const double l = dir.norm();
      if (l <= arrive) {
        d.active[vi] = 0;
        ++s.arrived;
        continue;
      }
      candidates.push_back({v, dir, l});
    }
    s.substeps = step + 1;
    if (candidates.empty()) break;
    done.assign(candidates.size(), 0);
    deferred.clear();

    // The blocks of a grid and of its shifted grids run on all threads; what none could
    // do runs on this thread after them. Whether blocks run depends on the problem,
    // never on the thread count.
    const bool inBlocks = p.blockSide > 0.0 && candidates.size() >= p.minBlockCandidates;
    for (const double shift : kBlockGridShifts) {
      if (!inBlocks) break;
      partition.assign(c, p.blockSide * L, shift);
      blocks.resize(static_cast<std::size_t>(partition.blockCount()));
      arenas.resize(blocks.size());
      for (BlockWork& b : blocks) {
        b.candidates.clear();
        b.given.clear();
      }
      for (std::size_t k = 0; k < candidates.size(); ++k)
        if (!done[k]) blocks[partition.owner(candidates[k].v)].candidates.push_back(k);
      deferred.handOut(c, partition, [&](int b) -> DeferredRepair& { return blocks[b].given; });
      deferred.clear();
      std::vector<int> busy;
      std::vector<std::size_t> weight;
      for (int b = 0; b < partition.blockCount(); ++b) {
        BlockWork& w = blocks[b];
        if (w.candidates.empty() && w.given.empty()) continue;
        busy.push_back(b);
        weight.push_back(w.candidates.size() + w.given.seeds.size() + w.given.smooth.size() + w.given.tets.size());
        fillBlockArena(c, arenas[b], w.candidates.size() + w.given.seeds.size() + w.given.tets.size());
      }
      const auto moveInBlock = [&](int b, BlockGuard& guard) {
        static thread_local std::vector<Tet> blockStar;
        static thread_local std::vector<Vertex> seeds, stuck;
        BlockWork& w = blocks[b];
        seeds.clear();
        stuck.clear();
        w.moves = 0;
        for (std::size_t k : w.candidates) {
          const Candidate& cand = candidates[k];
          c.star(cand.v, blockStar);
          if (!partition.inside(c, cand.v, blockStar)) continue;  // for a later grid
          done[k] = 1;
          const Outcome o = moveVertex(c, cand, blockStar, p, goodQuality, longEdge2);
          if (o == Outcome::Blocked) {
            stuck.push_back(cand.v);
            continue;
          }
          ++w.moves;
          if (o == Outcome::Moved) seeds.push_back(cand.v);
        }
        seeds.insert(seeds.end(), stuck.begin(), stuck.end());
        w.repair = seeds.empty() && w.given.empty() ? RepairStats{} : repairAround(c, seeds, rp, &guard, &w.given);
        std::swap(w.left, guard.deferred);
      };
      runBlocks(c, partition, busy, arenas, moveInBlock, &weight);
      for (int b : busy) {
        BlockWork& w = blocks[b];
        s.moves += w.moves;
        s.repair += w.repair;
        deferred.append(w.left);
        w.left.clear();
      }
      deferred.sortUnique();
    }

    // The rest on this thread.
    moved.clear();
    blocked.clear();
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      if (done[k]) continue;
      c.star(candidates[k].v, star);
      const Outcome o = moveVertex(c, candidates[k], star, p, goodQuality, longEdge2);
      if (o == Outcome::Blocked) {
        blocked.push_back(candidates[k].v);
        continue;
      }
      ++s.moves;
      ++s.serialMoves;
      if (o == Outcome::Moved) moved.push_back(candidates[k].v);
    }
    moved.insert(moved.end(), blocked.begin(), blocked.end());
    s.serialRepairs += static_cast<long>(deferred.seeds.size() + deferred.smooth.size() + deferred.tets.size());
    if (!moved.empty() || !deferred.empty()) s.repair += repairAround(c, moved, p.repair, nullptr, &deferred);
    d.fit(c);
    if (p.afterSubstep && !p.afterSubstep()) break;
  }
  s.unfinished = std::count(d.active.begin(), d.active.end(), 1);
  return s;
}

}  // namespace dsc
