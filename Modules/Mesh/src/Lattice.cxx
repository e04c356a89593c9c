#include "dsc/mesh/Lattice.h"

#include <algorithm>
#include <cmath>

#include "dsc/Error.h"

namespace dsc {

Complex buildLatticeComplex(const Box& box, double edgeLength,
                            const std::function<Label(const Vec3&)>& labelAt) {
  Complex c(box, edgeLength);
  const Vec3 ext = box.extent();
  int n[3];
  for (int a = 0; a < 3; ++a) {
    const double cells = std::round(ext[a] / edgeLength);
    if (!(cells < 2e4)) throw ParameterError("lattice: edge length too small for the box");
    n[a] = std::max(1, static_cast<int>(cells));
  }
  const double tets = 6.0 * n[0] * n[1] * n[2];
  if (tets > 2.0e9) throw ParameterError("lattice: too many tetrahedra for this edge length");

  auto vid = [&](int i, int j, int k) {
    return static_cast<Index>(i + (n[0] + 1) * (j + (n[1] + 1) * k));
  };
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i) {
        // Exact box coordinates on the last layer, so box vertices lie on their planes.
        Vec3 p(i == n[0] ? box.hi[0] : box.lo[0] + ext[0] * i / n[0],
               j == n[1] ? box.hi[1] : box.lo[1] + ext[1] * j / n[1],
               k == n[2] ? box.hi[2] : box.lo[2] + ext[2] * k / n[2]);
        c.addVertex(p);
      }

  // The six monotone paths from corner 000 to 111; corner bit a is the step along axis a.
  static constexpr int kPerm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                      {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        for (const auto& perm : kPerm) {
          int corner[3] = {0, 0, 0};
          std::array<Index, 4> v;
          v[0] = vid(i, j, k);
          for (int s = 0; s < 3; ++s) {
            corner[perm[s]] = 1;
            v[s + 1] = vid(i + corner[0], j + corner[1], k + corner[2]);
          }
          const Vec3& p0 = c.position(Vertex(v[0]));
          if (orient3d(p0, c.position(Vertex(v[1])), c.position(Vertex(v[2])),
                       c.position(Vertex(v[3]))) < 0.0)
            std::swap(v[1], v[2]);
          const Vec3 bc = 0.25 * (p0 + c.position(Vertex(v[1])) + c.position(Vertex(v[2])) +
                                  c.position(Vertex(v[3])));
          c.addTet(v, labelAt(bc));
        }
  c.buildAdjacency();
  return c;
}

}  // namespace dsc
