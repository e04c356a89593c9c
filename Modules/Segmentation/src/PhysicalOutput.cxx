#include "dsc/segmentation/PhysicalOutput.h"

#include "dsc/Error.h"
#include "dsc/Parallel.h"

namespace dsc {

TetMesh physicalTetMesh(const Complex& c, const ImageGeometry& g) {
  constexpr std::size_t kGrain = 1 << 15;
  const auto& d = g.direction;
  const double det = d[0] * (d[4] * d[8] - d[5] * d[7]) - d[1] * (d[3] * d[8] - d[5] * d[6]) +
                     d[2] * (d[3] * d[7] - d[4] * d[6]);
  // The live vertices and tetrahedra in index order, then their entries on all threads.
  const auto alive = [&](std::size_t n, auto isAlive) {
    return collectInChunks<Index>(n, kGrain, [&](std::size_t begin, std::size_t end, std::vector<Index>& out) {
      for (std::size_t i = begin; i < end; ++i)
        if (isAlive(static_cast<Index>(i))) out.push_back(static_cast<Index>(i));
    });
  };
  const std::vector<Index> vertices =
      alive(static_cast<std::size_t>(c.vertexCapacity()), [&](Index v) { return c.isAlive(Vertex(v)); });
  const std::vector<Index> tets = alive(static_cast<std::size_t>(c.tetCapacity()), [&](Index t) { return c.isAlive(Tet(t)); });
  TetMesh m;
  m.points.resize(vertices.size());
  m.tets.resize(tets.size());
  m.labels.resize(tets.size());
  std::vector<int> index(c.vertexCapacity(), -1);
  parallelFor(vertices.size(), kGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      const Vec3& x = c.position(Vertex(vertices[k]));
      index[vertices[k]] = static_cast<int>(k);
      m.points[k] = {g.origin[0] + d[0] * x[0] + d[1] * x[1] + d[2] * x[2],
                     g.origin[1] + d[3] * x[0] + d[4] * x[1] + d[5] * x[2],
                     g.origin[2] + d[6] * x[0] + d[7] * x[1] + d[8] * x[2]};
    }
  });
  parallelFor(tets.size(), kGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      const auto& tv = c.tetVertices(Tet(tets[k]));
      std::array<int, 4> q{index[tv[0]], index[tv[1]], index[tv[2]], index[tv[3]]};
      if (det < 0.0) std::swap(q[1], q[2]);
      m.tets[k] = q;
      m.labels[k] = c.label(Tet(tets[k]));
    }
  });
  return m;
}

LabelVolume labelVolumeOf(const VoxelLabelling& labels, const ImageGeometry& geometry) {
  if (labels.labels.size() != geometry.voxelCount())
    throw InternalError("labelVolumeOf: the labelling does not match the geometry");
  LabelVolume v;
  v.geometry = geometry;
  v.voxels.assign(labels.labels.begin(), labels.labels.end());
  return v;
}

}  // namespace dsc
