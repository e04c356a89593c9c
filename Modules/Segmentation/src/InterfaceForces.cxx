#include "dsc/segmentation/InterfaceForces.h"

#include <algorithm>
#include <utility>

#include "dsc/Parallel.h"
#include "dsc/mesh/InterfaceFaces.h"
#include "dsc/segmentation/TriangleQuadrature.h"

namespace dsc {

namespace {

// What one interface triangle adds to its three corners.
struct FaceForce {
  Index v[3];
  Vec3 external[3], internal[3];
  Vec3 areaNormal;  // area * unit normal
  double area = 0.0;
};

}  // namespace

void computeInterfaceForces(const Complex& c, const DataTerm& data, double alpha,
                            double voxelLength, InterfaceForces& out) {
  const std::size_t n = static_cast<std::size_t>(c.vertexCapacity());
  out.external.assign(n, Vec3::Zero());
  out.internal.assign(n, Vec3::Zero());
  out.normal.assign(n, Vec3::Zero());
  out.area.assign(n, 0.0);
  out.interfaceArea = 0.0;
  const double voxelArea = voxelLength * voxelLength;

  // Each face once; the outward normal of t points from a to b. The quadrature runs in
  // parallel over a block of faces at a time; the sums over faces are taken in the walk's
  // order, as a serial loop would. The block bounds the memory (a face's share is 192
  // bytes: a rough start at 512^3 has millions of interface faces).
  // Per call, not kept per host thread after the segmentation (Slicer, Python).
  const std::vector<InterfaceFace> faces = interfaceFaces(c);
  constexpr std::size_t kBlock = std::size_t{1} << 16;
  std::vector<FaceForce> force(std::min(faces.size(), kBlock));
  for (std::size_t first = 0; first < faces.size(); first += kBlock) {
    const std::size_t count = std::min(kBlock, faces.size() - first);
    parallelFor(count, 512, [&](std::size_t begin, std::size_t end) {
      static thread_local std::vector<QuadraturePoint> scratch;  // the rules of large triangles
      for (std::size_t j = begin; j < end; ++j) {
        const Tet t(faces[first + j].tet);
        const int i = faces[first + j].face;
        FaceForce& ff = force[j];
        const Label a = c.label(t), b = c.label(c.neighbour(t, i));
        const auto& tv = c.tetVertices(t);
        const auto& f = kFaceVertex[i];
        for (int k = 0; k < 3; ++k) ff.v[k] = tv[f[k]];
        const Vec3 p[3] = {c.position(Vertex(ff.v[0])), c.position(Vertex(ff.v[1])),
                           c.position(Vertex(ff.v[2]))};
        const Vec3 an = triangleAreaNormal(p[0], p[1], p[2]);
        const double twiceArea = an.norm();
        ff.area = 0.0;
        if (twiceArea <= 0.0) continue;
        const double area = 0.5 * twiceArea;
        const Vec3 nHat = an / twiceArea;
        ff.area = area;
        ff.areaNormal = area * nHat;

        // Data term: dE/dp_k = n * integral over the face of (cost_a - cost_b) xi_k dA.
        double g[3] = {0.0, 0.0, 0.0};
        for (const QuadraturePoint& q : quadratureRuleForArea(area / voxelArea, scratch)) {
          const Vec3 x = q.xi[0] * p[0] + q.xi[1] * p[1] + q.xi[2] * p[2];
          const double d = q.w * data.costDifference(a, b, x);
          for (int k = 0; k < 3; ++k) g[k] += d * q.xi[k];
        }
        for (int k = 0; k < 3; ++k) {
          ff.external[k] = (area * g[k]) * nHat;
          // d(area)/dp_k = n x (p_{k+2} - p_{k+1}) / 2, in the face's orientation order.
          ff.internal[k] = (0.5 * alpha * voxelLength) * nHat.cross(p[(k + 2) % 3] - p[(k + 1) % 3]);
        }
      }
    });
    for (std::size_t j = 0; j < count; ++j) {
      const FaceForce& ff = force[j];
      if (ff.area <= 0.0) continue;
      out.interfaceArea += ff.area;
      for (int k = 0; k < 3; ++k) {
        out.external[ff.v[k]] += ff.external[k];
        out.internal[ff.v[k]] += ff.internal[k];
        out.normal[ff.v[k]] += ff.areaNormal;
        out.area[ff.v[k]] += ff.area / 3.0;
      }
    }
  }
  parallelFor(n, 4096, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k)
      if (out.area[k] > 0.0) {
        out.external[k] /= out.area[k];
        out.internal[k] /= out.area[k];
      }
  });
}

}  // namespace dsc
