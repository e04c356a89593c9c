#include "dsc/segmentation/VoxelLabelling.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "dsc/HugePages.h"
#include "dsc/Parallel.h"

namespace dsc {

namespace {

struct Crossing {
  std::int32_t column;
  double z;
  std::uint8_t below, above;
};

double orient2d(const double* a, const double* b, const double* p) {
  return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
}

// Rasterises the xy-projection of triangle (v[0..2]) onto the column centres and calls
// f(column, barycentric) for each column it claims. Points exactly on an edge go to the
// side chosen by the edge's direction, with the edge taken in vertex-index order, so two
// triangles on opposite sides of a shared edge never both claim (nor both miss) a point.
template <class F>
void rasterise(const Complex& c, const std::array<Index, 3>& v, const VoxelGrid& g, F&& f) {
  double p[3][2];
  for (int k = 0; k < 3; ++k) {
    const Vec3& x = c.position(Vertex(v[k]));
    p[k][0] = x[0];
    p[k][1] = x[1];
  }
  const double area2 = orient2d(p[0], p[1], p[2]);
  if (area2 == 0.0) return;  // seen edge-on: no transversal crossing
  const double minx = std::min({p[0][0], p[1][0], p[2][0]}), maxx = std::max({p[0][0], p[1][0], p[2][0]});
  const double miny = std::min({p[0][1], p[1][1], p[2][1]}), maxy = std::max({p[0][1], p[1][1], p[2][1]});
  const int i0 = std::max(0, static_cast<int>(std::ceil(minx / g.spacing[0])));
  const int i1 = std::min(g.size[0] - 1, static_cast<int>(std::floor(maxx / g.spacing[0])));
  const int j0 = std::max(0, static_cast<int>(std::ceil(miny / g.spacing[1])));
  const int j1 = std::min(g.size[1] - 1, static_cast<int>(std::floor(maxy / g.spacing[1])));
  if (i0 > i1 || j0 > j1) return;
  // Per edge k (opposite vertex k): endpoints in index order, the side of vertex k, and
  // the side that claims points lying exactly on the edge.
  struct Edge {
    const double *a, *b;
    int inside, claim;
  } e[3];
  for (int k = 0; k < 3; ++k) {
    int s = (k + 1) % 3, t = (k + 2) % 3;
    if (v[s] > v[t]) std::swap(s, t);
    e[k].a = p[s];
    e[k].b = p[t];
    e[k].inside = orient2d(p[s], p[t], p[k]) > 0 ? 1 : -1;
    const double dx = p[t][0] - p[s][0], dy = p[t][1] - p[s][1];
    e[k].claim = (dy > 0 || (dy == 0 && dx > 0)) ? 1 : -1;
  }
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const double q[2] = {i * g.spacing[0], j * g.spacing[1]};
      double bary[3];
      bool in = true;
      for (int k = 0; k < 3 && in; ++k) {
        const double o = orient2d(e[k].a, e[k].b, q);
        const int side = o > 0 ? 1 : (o < 0 ? -1 : 0);
        in = side == e[k].inside || (side == 0 && e[k].claim == e[k].inside);
        bary[k] = std::abs(o);
      }
      if (!in) continue;
      const double sum = bary[0] + bary[1] + bary[2];
      if (sum <= 0.0) continue;
      for (double& b : bary) b /= sum;
      f(i + g.size[0] * j, bary);
    }
}

}  // namespace

void labelVoxels(const Complex& c, const VoxelGrid& g, VoxelLabelling& out, bool fillVoxels) {
  const int nx = g.size[0], ny = g.size[1], nz = g.size[2];
  const std::size_t columns = static_cast<std::size_t>(nx) * ny;
  const double zlo = c.box().lo[2];
  const double tol = 1e-9 * c.edgeLength();

  // The crossings and the bottom faces' claims, per chunk of tetrahedra in parallel,
  // then joined in chunk order: the same lists in the same order as one serial walk.
  struct Claim {
    std::int32_t column;
    std::int16_t label;
  };
  struct Part {
    std::vector<Crossing> crossings;
    std::vector<Claim> claims;
  };
  constexpr std::size_t kGrain = 8192;
  const std::size_t capacity = static_cast<std::size_t>(c.tetCapacity());
  // Per call (not kept per host thread after the segmentation).
  std::vector<Part> parts;
  parts.resize(chunkCount(capacity, kGrain));
  out.runs = std::vector<VoxelRun>{};  // the last call's runs are not kept beside the new ones
  parallelChunks(capacity, kGrain, [&](std::size_t chunk, std::size_t begin, std::size_t end) {
    Part part;  // moved into parts once filled: neighbouring chunks' lists share cache lines
    for (std::size_t ti = begin; ti < end; ++ti) {
      const Tet t(static_cast<Index>(ti));
      if (!c.isAlive(t)) continue;
      const auto& tv = c.tetVertices(t);
      for (int i = 0; i < 4; ++i) {
        const auto& f = kFaceVertex[i];
        const std::array<Index, 3> fv{tv[f[0]], tv[f[1]], tv[f[2]]};
        const Tet n = c.neighbour(t, i);
        if (!n.isValid()) {
          // A face on the bottom of the box gives the label at the start of its columns.
          bool bottom = true;
          for (Index x : fv) bottom &= std::abs(c.position(Vertex(x))[2] - zlo) <= tol;
          if (!bottom) continue;
          const auto l = static_cast<std::int16_t>(c.label(t));
          rasterise(c, fv, g, [&](int col, const double*) { part.claims.push_back({col, l}); });
          continue;
        }
        const Label a = c.label(t), b = c.label(n);
        if (a >= b) continue;  // each interface face once, from its lower-label side
        const Vec3 p0 = c.position(Vertex(fv[0])), p1 = c.position(Vertex(fv[1])),
                   p2 = c.position(Vertex(fv[2]));
        // The outward normal of t points from a into b: upwards means a lies below.
        const bool aBelow = triangleAreaNormal(p0, p1, p2)[2] > 0.0;
        rasterise(c, fv, g, [&](int col, const double* bary) {
          // bary[k] weighs the vertex opposite edge k, i.e. vertex k.
          const double z = bary[0] * p0[2] + bary[1] * p1[2] + bary[2] * p2[2];
          part.crossings.push_back({col, z, static_cast<std::uint8_t>(aBelow ? a : b),
                                    static_cast<std::uint8_t>(aBelow ? b : a)});
        });
      }
    }
    parts[chunk] = std::move(part);
  });
  std::vector<std::int16_t> start;
  std::vector<Crossing> sorted;
  std::vector<std::int32_t> offset, fill;
  start.assign(columns, -1);
  offset.assign(columns + 1, 0);
  const std::size_t chunks = chunkCount(capacity, kGrain);
  for (std::size_t k = 0; k < chunks; ++k) {
    for (const Claim& x : parts[k].claims) start[x.column] = x.label;
    for (const Crossing& x : parts[k].crossings) ++offset[x.column + 1];
  }

  // Counting sort of the crossings by column, then by height within each column.
  for (std::size_t k = 0; k < columns; ++k) offset[k + 1] += offset[k];
  resizeOnHugePages(sorted, static_cast<std::size_t>(offset[columns]));
  fill.assign(offset.begin(), offset.end() - 1);
  for (std::size_t k = 0; k < chunks; ++k)
    for (const Crossing& x : parts[k].crossings) sorted[fill[x.column]++] = x;
  // Each list exists once at a time: the chunks' crossings go before the runs are made,
  // the sorted ones before the runs are joined, each chunk's runs as it is joined.
  parts = std::vector<Part>{};
  fill = std::vector<std::int32_t>{};

  // Runs per block of columns in parallel, joined in column order.
  struct RunPart {
    std::vector<VoxelRun> runs;
    long inconsistent = 0;
  };
  const std::size_t colGrain = std::max<std::size_t>(64, columns / 64);
  std::vector<RunPart> runParts;
  runParts.resize(chunkCount(columns, colGrain));
  const double invDz = 1.0 / g.spacing[2];
  parallelChunks(columns, colGrain, [&](std::size_t chunk, std::size_t begin, std::size_t end) {
    RunPart& part = runParts[chunk];
    part.runs.clear();
    part.inconsistent = 0;
    for (std::size_t col = begin; col < end; ++col) {
      Crossing* b = sorted.data() + offset[col];
      Crossing* e = sorted.data() + offset[col + 1];
      std::sort(b, e, [](const Crossing& x, const Crossing& y) { return x.z < y.z; });
      int label = start[col] >= 0 ? start[col] : (b != e ? b->below : 0);
      int k0 = 0;
      for (Crossing* x = b; x != e && k0 < nz; ++x) {
        // Voxel centres k dz <= x->z keep the current label (a crossing exactly at a
        // centre takes effect after it, as the per-voxel walk did).
        const int k1 = std::clamp(static_cast<int>(std::floor(x->z * invDz)) + 1, k0, nz);
        if (x->below != label) ++part.inconsistent;
        if (k1 > k0)
          part.runs.push_back({static_cast<std::int32_t>(col), k0, k1, static_cast<std::uint8_t>(label)});
        k0 = k1;
        label = x->above;
      }
      if (k0 < nz)
        part.runs.push_back({static_cast<std::int32_t>(col), k0, nz, static_cast<std::uint8_t>(label)});
    }
  });
  sorted = std::vector<Crossing>{};
  std::size_t total = 0;
  for (const RunPart& part : runParts) total += part.runs.size();
  reserveOnHugePages(out.runs, total);
  out.inconsistentCrossings = 0;
  for (RunPart& part : runParts) {
    out.runs.insert(out.runs.end(), part.runs.begin(), part.runs.end());
    out.inconsistentCrossings += part.inconsistent;
    part.runs = std::vector<VoxelRun>{};
  }
  if (fillVoxels) {
    resizeOnHugePages(out.labels, columns * static_cast<std::size_t>(nz));
    parallelFor(out.runs.size(), 4096, [&](std::size_t begin, std::size_t end) {
      for (std::size_t j = begin; j < end; ++j) {
        const VoxelRun& r = out.runs[j];
        for (int k = r.k0; k < r.k1; ++k) out.labels[r.column + columns * static_cast<std::size_t>(k)] = r.label;
      }
    });
  }
}

}  // namespace dsc
