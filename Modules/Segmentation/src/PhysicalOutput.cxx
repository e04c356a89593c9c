#include "dsc/segmentation/PhysicalOutput.h"

#include "dsc/Error.h"

namespace dsc {

TetMesh physicalTetMesh(const Complex& c, const ImageGeometry& g) {
  TetMesh m;
  const auto& d = g.direction;
  const double det = d[0] * (d[4] * d[8] - d[5] * d[7]) - d[1] * (d[3] * d[8] - d[5] * d[6]) +
                     d[2] * (d[3] * d[7] - d[4] * d[6]);
  std::vector<int> index(c.vertexCapacity(), -1);
  for (Index v = 0; v < c.vertexCapacity(); ++v) {
    if (!c.isAlive(Vertex(v))) continue;
    const Vec3& x = c.position(Vertex(v));
    index[v] = static_cast<int>(m.points.size());
    m.points.push_back({g.origin[0] + d[0] * x[0] + d[1] * x[1] + d[2] * x[2],
                        g.origin[1] + d[3] * x[0] + d[4] * x[1] + d[5] * x[2],
                        g.origin[2] + d[6] * x[0] + d[7] * x[1] + d[8] * x[2]});
  }
  for (Index t = 0; t < c.tetCapacity(); ++t) {
    if (!c.isAlive(Tet(t))) continue;
    const auto& tv = c.tetVertices(Tet(t));
    std::array<int, 4> q{index[tv[0]], index[tv[1]], index[tv[2]], index[tv[3]]};
    if (det < 0.0) std::swap(q[1], q[2]);
    m.tets.push_back(q);
    m.labels.push_back(c.label(Tet(t)));
  }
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
