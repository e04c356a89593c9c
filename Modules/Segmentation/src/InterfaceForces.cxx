#include "dsc/segmentation/InterfaceForces.h"

#include "dsc/mesh/InterfaceFaces.h"
#include "dsc/segmentation/TriangleQuadrature.h"

namespace dsc {

void computeInterfaceForces(const Complex& c, const DataTerm& data, double alpha,
                            double voxelLength, InterfaceForces& out) {
  const std::size_t n = static_cast<std::size_t>(c.vertexCapacity());
  out.external.assign(n, Vec3::Zero());
  out.internal.assign(n, Vec3::Zero());
  out.normal.assign(n, Vec3::Zero());
  out.area.assign(n, 0.0);
  out.interfaceArea = 0.0;
  const double voxelArea = voxelLength * voxelLength;
  static thread_local std::vector<QuadraturePoint> rule;

  // Each face once; the outward normal of t points from a to b.
  forEachInterfaceFace(c, [&](Tet t, int i) {
    const Label a = c.label(t), b = c.label(c.neighbour(t, i));
    const auto& tv = c.tetVertices(t);
    const auto& f = kFaceVertex[i];
    const Index v[3] = {tv[f[0]], tv[f[1]], tv[f[2]]};
    const Vec3 p[3] = {c.position(Vertex(v[0])), c.position(Vertex(v[1])),
                       c.position(Vertex(v[2]))};
    const Vec3 an = triangleAreaNormal(p[0], p[1], p[2]);
    const double twiceArea = an.norm();
    if (twiceArea <= 0.0) return;
    const double area = 0.5 * twiceArea;
    const Vec3 nHat = an / twiceArea;
    out.interfaceArea += area;

    // Data term: dE/dp_k = n * integral over the face of (cost_a - cost_b) xi_k dA.
    rule.clear();
    quadratureForArea(area / voxelArea, rule);
    double g[3] = {0.0, 0.0, 0.0};
    for (const QuadraturePoint& q : rule) {
      const Vec3 x = q.xi[0] * p[0] + q.xi[1] * p[1] + q.xi[2] * p[2];
      const double d = q.w * data.costDifference(a, b, x);
      for (int k = 0; k < 3; ++k) g[k] += d * q.xi[k];
    }
    for (int k = 0; k < 3; ++k) {
      out.external[v[k]] += (area * g[k]) * nHat;
      // d(area)/dp_k = n x (p_{k+2} - p_{k+1}) / 2, in the face's orientation order.
      out.internal[v[k]] += (0.5 * alpha * voxelLength) * nHat.cross(p[(k + 2) % 3] - p[(k + 1) % 3]);
      out.normal[v[k]] += area * nHat;
      out.area[v[k]] += area / 3.0;
    }
  });
  for (std::size_t k = 0; k < n; ++k)
    if (out.area[k] > 0.0) {
      out.external[k] /= out.area[k];
      out.internal[k] /= out.area[k];
    }
}

}  // namespace dsc
