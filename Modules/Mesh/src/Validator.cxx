#include "dsc/mesh/Validator.h"

#include <algorithm>
#include <sstream>

namespace dsc {

std::string ValidationReport::summary() const {
  std::ostringstream os;
  for (const auto& v : violations) os << v << "\n";
  if (violationCount > static_cast<long>(violations.size()))
    os << "... and " << violationCount - static_cast<long>(violations.size()) << " more\n";
  return os.str();
}

ValidationReport validateComplex(const Complex& c, const ValidationParameters& p) {
  ValidationReport r;
  r.minQuality = 1.0;
  auto fail = [&](const std::string& what) {
    if (static_cast<int>(r.violations.size()) < p.maxReported) r.violations.push_back(what);
    ++r.violationCount;
  };

  struct FaceRec {
    std::array<Index, 3> key;
    Index tet;
    int face;
  };
  std::vector<FaceRec> faces;
  faces.reserve(static_cast<std::size_t>(c.tetCount()) * 4);
  std::vector<int> used(c.vertexCapacity(), 0);  // tetrahedra per vertex

  for (Index ti = 0; ti < c.tetCapacity(); ++ti) {
    const Tet t(ti);
    if (!c.isAlive(t)) continue;
    const auto& v = c.tetVertices(t);
    bool verticesOk = true;
    for (int i = 0; i < 4; ++i) {
      if (v[i] < 0 || v[i] >= c.vertexCapacity() || !c.isAlive(Vertex(v[i]))) verticesOk = false;
      for (int j = 0; j < i; ++j)
        if (v[i] == v[j]) verticesOk = false;
    }
    if (!verticesOk) {
      fail("tet " + std::to_string(ti) + ": dead, repeated or out-of-range vertex");
      continue;
    }
    for (Index x : v) ++used[x];
    const double q = c.quality(t);
    r.minQuality = std::min(r.minQuality, q);
    const double vol = c.volume(t);
    r.volumeSum += vol;
    if (!(vol > 0.0)) fail("tet " + std::to_string(ti) + ": not positively oriented");
    else if (!(q > p.degenerateQuality))
      fail("tet " + std::to_string(ti) + ": quality " + std::to_string(q) + " at or below bound");
    for (int i = 0; i < 4; ++i) {
      const auto& f = kFaceVertex[i];
      std::array<Index, 3> key{v[f[0]], v[f[1]], v[f[2]]};
      std::sort(key.begin(), key.end());
      faces.push_back({key, ti, i});
    }
  }
  if (r.violationCount > 0) return r;  // adjacency checks below assume sane tetrahedra

  std::sort(faces.begin(), faces.end(), [](const FaceRec& a, const FaceRec& b) {
    return a.key < b.key || (a.key == b.key && a.tet < b.tet);
  });
  const Box& box = c.box();
  const double tol = 1e-9 * c.edgeLength();
  for (std::size_t k = 0; k < faces.size();) {
    std::size_t e = k + 1;
    while (e < faces.size() && faces[e].key == faces[k].key) ++e;
    const FaceRec& f = faces[k];
    if (e - k > 2) {
      fail("face shared by " + std::to_string(e - k) + " tetrahedra");
    } else if (e - k == 2) {
      const FaceRec& g = faces[k + 1];
      if (c.neighbour(Tet(f.tet), f.face).idx() != g.tet ||
          c.neighbour(Tet(g.tet), g.face).idx() != f.tet)
        fail("tets " + std::to_string(f.tet) + "/" + std::to_string(g.tet) +
             ": neighbour links do not match their shared face");
    } else {
      if (c.neighbour(Tet(f.tet), f.face).isValid())
        fail("tet " + std::to_string(f.tet) + ": neighbour across an unshared face");
      bool onPlane = false;
      for (int a = 0; a < 3 && !onPlane; ++a)
        for (double plane : {box.lo[a], box.hi[a]}) {
          bool all = true;
          for (Index x : f.key) all &= std::abs(c.position(Vertex(x))[a] - plane) <= tol;
          onPlane |= all;
        }
      if (!onPlane) fail("tet " + std::to_string(f.tet) + ": unshared face inside the box (hole)");
    }
    k = e;
  }

  const double boxVolume = box.volume();
  if (std::abs(r.volumeSum - boxVolume) > p.volumeTolerance * boxVolume)
    fail("volume sum " + std::to_string(r.volumeSum) + " differs from box volume " +
         std::to_string(boxVolume));

  std::vector<Tet> star, remembered;
  for (Index vi = 0; vi < c.vertexCapacity(); ++vi) {
    const Vertex v(vi);
    if (!c.isAlive(v)) continue;
    const std::string name = "vertex " + std::to_string(vi);
    if (!used[vi]) {
      fail(name + ": alive but in no tetrahedron");
      continue;
    }
    const Tet t = c.incidentTet(v);
    if (!t.isValid() || !c.isAlive(t) || c.localIndex(t, v) < 0) {
      fail(name + ": incident tetrahedron does not contain it");
      continue;
    }
    // The star must be one face-connected piece (a ball or half-ball), not a pinch.
    c.walkStar(v, star);
    if (static_cast<int>(star.size()) != used[vi])
      fail(name + ": star not connected (" + std::to_string(star.size()) + " of " +
           std::to_string(used[vi]) + " tetrahedra reachable)");
    // What this thread remembers of the star must be what the walk gives.
    c.star(v, remembered);
    if (remembered != star) fail(name + ": the remembered star differs from its walk");
    const Vec3& x = c.position(v);
    if (((x - box.lo).array() < -tol).any() || ((x - box.hi).array() > tol).any())
      fail(name + ": outside the box");
    if (c.boxMask(v) != c.boxMaskOf(x)) fail(name + ": box mask does not match its position");
    const std::uint8_t flags = c.computeVertexFlags(v);
    if (c.isInterface(v) != ((flags & Complex::kInterface) != 0))
      fail(name + ": stale interface flag");
    if (c.isJunction(v) != ((flags & Complex::kJunction) != 0))
      fail(name + ": stale junction flag");
  }
  return r;
}

}  // namespace dsc
