#include "dsc/fem/BoundaryGrading.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <tuple>
#include <vector>

#include "dsc/Error.h"

namespace dsc {

namespace {

using Point = std::array<double, 3>;

double distance(const Point& a, const Point& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// The interface vertices with their sizes h_v in a uniform grid, answering
// min_v (h_v + g * |x - v|) by searching shells of cells outwards from x until no
// farther cell can do better.
class SizeField {
 public:
  SizeField(std::vector<Point> sites, std::vector<double> sizes, double gradation)
      : sites_(std::move(sites)), sizes_(std::move(sizes)), g_(gradation) {
    lo_ = hi_ = sites_.front();
    for (const Point& p : sites_)
      for (std::size_t d = 0; d < 3; ++d) {
        lo_[d] = std::min(lo_[d], p[d]);
        hi_[d] = std::max(hi_[d], p[d]);
      }
    double extent = 0.0;
    for (std::size_t d = 0; d < 3; ++d) extent = std::max(extent, hi_[d] - lo_[d]);
    // About two sites per cell on a surface-like set.
    const double cells = std::max(1.0, std::sqrt(static_cast<double>(sites_.size()) / 2.0));
    cell_ = extent > 0.0 ? extent / cells : 1.0;
    for (std::size_t d = 0; d < 3; ++d) n_[d] = 1 + static_cast<int>((hi_[d] - lo_[d]) / cell_);
    buckets_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2], {});
    for (std::size_t i = 0; i < sites_.size(); ++i) buckets_[bucketOf(cellOf(sites_[i]))].push_back(static_cast<int>(i));
    minSize_ = *std::min_element(sizes_.begin(), sizes_.end());
  }

  double operator()(const Point& x) const {
    const std::array<int, 3> c = cellOf(x);
    double best = std::numeric_limits<double>::infinity();
    const int maxShell = std::max({n_[0], n_[1], n_[2]}) + 1;
    for (int r = 0; r <= maxShell; ++r) {
      // Sites in shell r are at least (r - 1) cells away, as x may be outside the grid:
      // the distance from x to the grid box plus (r - 1) * cell.
      const double reach = std::max(0.0, (r - 1) * cell_) + outside(x);
      if (minSize_ + g_ * reach >= best) break;
      for (int i = c[0] - r; i <= c[0] + r; ++i)
        for (int j = c[1] - r; j <= c[1] + r; ++j)
          for (int k = c[2] - r; k <= c[2] + r; ++k) {
            if (std::max({std::abs(i - c[0]), std::abs(j - c[1]), std::abs(k - c[2])}) != r) continue;
            if (i < 0 || j < 0 || k < 0 || i >= n_[0] || j >= n_[1] || k >= n_[2]) continue;
            for (const int s : buckets_[bucketOf({i, j, k})])
              best = std::min(best, sizes_[static_cast<std::size_t>(s)] + g_ * distance(x, sites_[static_cast<std::size_t>(s)]));
          }
    }
    return best;
  }

 private:
  std::array<int, 3> cellOf(const Point& p) const {
    std::array<int, 3> c{};
    for (std::size_t d = 0; d < 3; ++d)
      c[d] = std::clamp(static_cast<int>(std::floor((p[d] - lo_[d]) / cell_)), 0, n_[d] - 1);
    return c;
  }
  std::size_t bucketOf(const std::array<int, 3>& c) const {
    return static_cast<std::size_t>(c[0]) + static_cast<std::size_t>(n_[0]) * (c[1] + static_cast<std::size_t>(n_[1]) * c[2]);
  }
  double outside(const Point& x) const {
    double s = 0.0;
    for (std::size_t d = 0; d < 3; ++d) {
      const double e = std::max({0.0, lo_[d] - x[d], x[d] - hi_[d]});
      s += e * e;
    }
    return std::sqrt(s);
  }

  std::vector<Point> sites_;
  std::vector<double> sizes_;
  double g_;
  Point lo_{}, hi_{};
  double cell_ = 1.0, minSize_ = 0.0;
  std::array<int, 3> n_{};
  std::vector<std::vector<int>> buckets_;
};

// The tetrahedra of one edge and what its faces are.
struct EdgeStar {
  std::vector<int> tets;
  std::vector<int> apexes;  // third vertex of every boundary face on the edge
  bool interface = false;   // some face on the edge lies between two labels
};

class Grader {
 public:
  explicit Grader(TetMesh& m) : m_(m), stars_(m.points.size()) {
    for (std::size_t t = 0; t < m_.tets.size(); ++t)
      for (const int v : m_.tets[t]) stars_[static_cast<std::size_t>(v)].push_back(static_cast<int>(t));
  }

  // O(|star(a)|).
  EdgeStar edgeStar(int a, int b) const {
    EdgeStar e;
    for (const int t : stars_[static_cast<std::size_t>(a)])
      if (has(t, b)) e.tets.push_back(t);
    // Every face (a, b, x) on the edge belongs to tetrahedra of the edge: once = boundary,
    // twice with two labels = interface.
    std::vector<std::pair<int, int>> apexLabel;  // (x, label) per tet and face
    for (const int t : e.tets)
      for (const int x : m_.tets[static_cast<std::size_t>(t)])
        if (x != a && x != b) apexLabel.push_back({x, m_.labels[static_cast<std::size_t>(t)]});
    std::sort(apexLabel.begin(), apexLabel.end());
    for (std::size_t i = 0; i < apexLabel.size();) {
      std::size_t j = i + 1;
      while (j < apexLabel.size() && apexLabel[j].first == apexLabel[i].first) ++j;
      if (j - i == 1) e.apexes.push_back(apexLabel[i].first);
      else if (apexLabel[i].second != apexLabel[j - 1].second) e.interface = true;
      i = j;
    }
    return e;
  }

  // Midpoint split of edge (a, b): tet (a, b, c, d) becomes (a, m, c, d) in its slot
  // and (m, b, c, d) appended (vertex b replaced by m, then a by m: both positive).
  int split(int a, int b, const EdgeStar& e) {
    const Point& pa = m_.points[static_cast<std::size_t>(a)];
    const Point& pb = m_.points[static_cast<std::size_t>(b)];
    const int mid = static_cast<int>(m_.points.size());
    m_.points.push_back({0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1]), 0.5 * (pa[2] + pb[2])});
    stars_.emplace_back();
    auto& starB = stars_[static_cast<std::size_t>(b)];
    for (const int t : e.tets) {
      std::array<int, 4> lower = m_.tets[static_cast<std::size_t>(t)], upper = lower;
      for (std::size_t k = 0; k < 4; ++k) {
        if (lower[k] == b) lower[k] = mid;
        if (upper[k] == a) upper[k] = mid;
      }
      const int fresh = static_cast<int>(m_.tets.size());
      m_.tets[static_cast<std::size_t>(t)] = lower;
      m_.tets.push_back(upper);
      m_.labels.push_back(m_.labels[static_cast<std::size_t>(t)]);
      std::replace(starB.begin(), starB.end(), t, fresh);
      stars_[static_cast<std::size_t>(mid)].push_back(t);
      stars_[static_cast<std::size_t>(mid)].push_back(fresh);
      for (const int v : upper)
        if (v != mid && v != b) stars_[static_cast<std::size_t>(v)].push_back(fresh);
    }
    return mid;
  }

 private:
  bool has(int t, int v) const {
    const auto& q = m_.tets[static_cast<std::size_t>(t)];
    return q[0] == v || q[1] == v || q[2] == v || q[3] == v;
  }

  TetMesh& m_;
  std::vector<std::vector<int>> stars_;
};

}  // namespace

BoundaryGradingStats gradeBoundaryToInterfaces(TetMesh& mesh, const BoundaryGradingParameters& parameters) {
  if (!(parameters.gradation >= 0.0 && std::isfinite(parameters.gradation)))
    throw ParameterError("gradeBoundaryToInterfaces: the gradation must be >= 0");
  BoundaryGradingStats stats;

  // Boundary and interface faces from one sort of all faces.
  struct FaceUse {
    std::array<int, 3> key;
    int tet;
  };
  std::vector<FaceUse> faces;
  faces.reserve(mesh.tets.size() * 4);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 3> k{};
      std::size_t n = 0;
      for (int j = 0; j < 4; ++j)
        if (j != skip) k[n++] = mesh.tets[t][static_cast<std::size_t>(j)];
      std::sort(k.begin(), k.end());
      faces.push_back({k, static_cast<int>(t)});
    }
  std::sort(faces.begin(), faces.end(), [](const FaceUse& x, const FaceUse& y) { return x.key < y.key; });
  std::vector<std::pair<int, int>> boundaryEdges, interfaceEdges;
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].key == faces[i].key) ++j;
    const auto& k = faces[i].key;
    const std::pair<int, int> edges[3] = {{k[0], k[1]}, {k[0], k[2]}, {k[1], k[2]}};
    if (j - i == 1) boundaryEdges.insert(boundaryEdges.end(), edges, edges + 3);
    else if (mesh.labels[static_cast<std::size_t>(faces[i].tet)] != mesh.labels[static_cast<std::size_t>(faces[i + 1].tet)])
      interfaceEdges.insert(interfaceEdges.end(), edges, edges + 3);
    i = j;
  }
  if (interfaceEdges.empty()) return stats;
  std::sort(interfaceEdges.begin(), interfaceEdges.end());
  interfaceEdges.erase(std::unique(interfaceEdges.begin(), interfaceEdges.end()), interfaceEdges.end());
  std::sort(boundaryEdges.begin(), boundaryEdges.end());
  boundaryEdges.erase(std::unique(boundaryEdges.begin(), boundaryEdges.end()), boundaryEdges.end());

  // h_v: the mean length of v's interface edges.
  std::vector<double> sum(mesh.points.size(), 0.0);
  std::vector<int> count(mesh.points.size(), 0);
  for (const auto& [a, b] : interfaceEdges) {
    const double l = distance(mesh.points[static_cast<std::size_t>(a)], mesh.points[static_cast<std::size_t>(b)]);
    for (const int v : {a, b}) {
      sum[static_cast<std::size_t>(v)] += l;
      ++count[static_cast<std::size_t>(v)];
    }
  }
  std::vector<Point> sites;
  std::vector<double> sizes;
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
    if (count[v] > 0) {
      sites.push_back(mesh.points[v]);
      sizes.push_back(sum[v] / count[v]);
    }
  const SizeField target(std::move(sites), std::move(sizes), parameters.gradation);

  // Longest relative to the target first; entries are re-checked when popped.
  using Entry = std::tuple<double, int, int>;  // (length / target, a, b)
  std::priority_queue<Entry> queue;
  const auto consider = [&](int a, int b) {
    const Point& pa = mesh.points[static_cast<std::size_t>(a)];
    const Point& pb = mesh.points[static_cast<std::size_t>(b)];
    const Point mid{0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1]), 0.5 * (pa[2] + pb[2])};
    const double ratio = distance(pa, pb) / target(mid);
    if (ratio > 1.0) queue.push({ratio, std::min(a, b), std::max(a, b)});
  };
  for (const auto& [a, b] : boundaryEdges) consider(a, b);

  Grader grader(mesh);
  const long splitCap = 64L * static_cast<long>(boundaryEdges.size()) + 1000;
  while (!queue.empty()) {
    const auto [ratio, a, b] = queue.top();
    queue.pop();
    const EdgeStar e = grader.edgeStar(a, b);
    if (e.tets.empty() || e.apexes.empty() || e.interface) continue;  // gone, inner, or kept
    // Only the longest edge of each of its boundary triangles is split (longest-edge
    // bisection): splitting a shorter one next to an interface edge, which is never
    // split, would add points converging on one spot forever.
    const double len = distance(mesh.points[static_cast<std::size_t>(a)], mesh.points[static_cast<std::size_t>(b)]);
    bool longest = true;
    for (const int x : e.apexes) {
      const Point& px = mesh.points[static_cast<std::size_t>(x)];
      longest &= distance(px, mesh.points[static_cast<std::size_t>(a)]) <= len &&
                 distance(px, mesh.points[static_cast<std::size_t>(b)]) <= len;
    }
    if (!longest) continue;
    const int m = grader.split(a, b, e);
    ++stats.splits;
    consider(a, m);
    consider(m, b);
    for (const int x : e.apexes) {
      consider(m, x);
      consider(a, x);  // may now be the longest of its new triangle
      consider(b, x);
    }
    if (stats.splits > splitCap) break;  // a safety net: longest-edge bisection terminates
  }
  return stats;
}

}  // namespace dsc
