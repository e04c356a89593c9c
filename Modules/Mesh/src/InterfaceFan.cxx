#include "dsc/mesh/InterfaceFan.h"

#include "dsc/mesh/Geometry.h"

namespace dsc {

InterfaceFan interfaceFan(const Complex& c, Vertex v, const std::vector<Tet>& star) {
  InterfaceFan fan;
  for (Tet t : star)
    for (int i = 0; i < 4; ++i) {
      if (c.tetVertex(t, i) == v || !c.isInterfaceFace(t, i)) continue;
      if (c.label(t) > c.label(c.neighbour(t, i))) continue;  // each face once
      const auto& tv = c.tetVertices(t);
      const auto& f = kFaceVertex[i];
      // Rotate the face so that v comes first, keeping its orientation.
      int k = 0;
      while (tv[f[k]] != v.idx()) ++k;
      const Vec3& q1 = c.position(Vertex(tv[f[(k + 1) % 3]]));
      const Vec3& q2 = c.position(Vertex(tv[f[(k + 2) % 3]]));
      const Vec3 an = triangleAreaNormal(c.position(v), q1, q2);
      fan.areaNormal += an;
      const double len = an.norm();
      if (len > 0.0) {
        fan.areaGradient += 0.5 * (an / len).cross(q2 - q1);
        fan.lumpedArea += len / 6.0;
      }
      for (int j = 0; j < 3; ++j)
        if (tv[f[j]] != v.idx()) {
          fan.neighbourSum += c.position(Vertex(tv[f[j]]));
          ++fan.neighbourCount;
        }
    }
  return fan;
}

double interfaceMeanCurvature(const Complex& c, Vertex v) {
  if (!c.isInterface(v)) return 0.0;
  static thread_local std::vector<Tet> star;
  c.star(v, star);
  const InterfaceFan fan = interfaceFan(c, v, star);
  return fan.lumpedArea > 0.0 ? fan.areaGradient.norm() / (2.0 * fan.lumpedArea) : 0.0;
}

}  // namespace dsc
