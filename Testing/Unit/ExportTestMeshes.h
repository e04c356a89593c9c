// Test meshes for the export tests, built in code: a box [0,2]x[0,1]x[0,1] cut into
// cubes, each cube into the 6 Kuhn tetrahedra around its main diagonal (conforming
// across cubes), all positively oriented; labels by region. Plus a physical transform
// (anisotropic scale, rotation, translation) and helpers to run the Python reader.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "TestSupport.h"
#include "dsc/TetMesh.h"

namespace dsc::test {

// The region labels of the box: 0 for x < 1; for x > 1, 1 below z = 0.5 and 2 above.
// On an interface the smaller label (the rasteriser's tie rule).
inline int boxLabel(const std::array<double, 3>& p) {
  if (p[0] <= 1.0) return 0;
  return p[2] <= 0.5 ? 1 : 2;
}

inline double det3(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c,
                   const std::array<double, 3>& d) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
}

// n = cubes per unit length (the box has 2n x n x n cubes, 12 n^3 tetrahedra).
// threeLabels false: labels 0 and 1 split at x = 1.
inline TetMesh kuhnBox(int n = 2, bool threeLabels = true) {
  TetMesh mesh;
  const int nx = 2 * n, ny = n, nz = n;
  const auto id = [&](int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); };
  for (int k = 0; k <= nz; ++k) {
    for (int j = 0; j <= ny; ++j) {
      for (int i = 0; i <= nx; ++i) mesh.points.push_back({double(i) / n, double(j) / n, double(k) / n});
    }
  }
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        for (const auto& perm : perms) {
          std::array<int, 3> c{i, j, k};
          std::array<int, 4> tet{};
          tet[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[perm[s]];
            tet[s + 1] = id(c[0], c[1], c[2]);
          }
          const auto& P = mesh.points;
          if (det3(P[tet[0]], P[tet[1]], P[tet[2]], P[tet[3]]) < 0) std::swap(tet[2], tet[3]);
          std::array<double, 3> centroid{};
          for (int v : tet) {
            for (int a = 0; a < 3; ++a) centroid[a] += P[v][a] / 4;
          }
          mesh.tets.push_back(tet);
          mesh.labels.push_back(threeLabels ? boxLabel(centroid) : (centroid[0] < 1.0 ? 0 : 1));
        }
      }
    }
  }
  return mesh;
}

// A proper rigid-plus-scale map q = R * diag(scale) * p + t (keeps orientation).
struct PhysicalTransform {
  std::array<double, 9> rotation{};  // row-major, orthonormal, det +1
  std::array<double, 3> scale{1.5, 0.7, 2.25};
  std::array<double, 3> translation{-12.5, 40.25, 101.0};

  static PhysicalTransform example() {
    // Rotation about the axis (1,2,2)/3 by 0.7 rad (Rodrigues).
    PhysicalTransform t;
    const double ax[3] = {1.0 / 3, 2.0 / 3, 2.0 / 3};
    const double c = std::cos(0.7), s = std::sin(0.7), C = 1 - c;
    t.rotation = {c + ax[0] * ax[0] * C,         ax[0] * ax[1] * C - ax[2] * s, ax[0] * ax[2] * C + ax[1] * s,
                  ax[1] * ax[0] * C + ax[2] * s, c + ax[1] * ax[1] * C,         ax[1] * ax[2] * C - ax[0] * s,
                  ax[2] * ax[0] * C - ax[1] * s, ax[2] * ax[1] * C + ax[0] * s, c + ax[2] * ax[2] * C};
    return t;
  }
  std::array<double, 3> apply(const std::array<double, 3>& p) const {
    const double s[3] = {scale[0] * p[0], scale[1] * p[1], scale[2] * p[2]};
    std::array<double, 3> q{};
    for (int r = 0; r < 3; ++r) {
      q[r] = translation[r] + rotation[3 * r] * s[0] + rotation[3 * r + 1] * s[1] + rotation[3 * r + 2] * s[2];
    }
    return q;
  }
  std::array<double, 3> invert(const std::array<double, 3>& q) const {
    const double d[3] = {q[0] - translation[0], q[1] - translation[1], q[2] - translation[2]};
    std::array<double, 3> p{};
    for (int c = 0; c < 3; ++c) {
      p[c] = (rotation[c] * d[0] + rotation[3 + c] * d[1] + rotation[6 + c] * d[2]) / scale[c];
    }
    return p;
  }
};

inline TetMesh transformed(TetMesh mesh, const PhysicalTransform& t) {
  for (auto& p : mesh.points) p = t.apply(p);
  return mesh;
}

inline const char* kPython = "/usr/bin/python3";

// True if Debian's python3 with meshio is there (it is a test dependency).
inline bool haveMeshio() {
  static const bool ok = runCommand(std::string(kPython) + " -c 'import meshio'").exitCode == 0;
  return ok;
}

// What export_roundtrip.py read.
struct ReadBack {
  int exitCode = -1;
  std::string output;
  std::size_t points = 0, tets = 0, triangles = 0;
  double minDet = 0, surfaceVolume = 0;
  std::array<double, 3> coordSum{};
  std::vector<std::pair<std::string, std::array<double, 12>>> tetList;  // label, vertices
  std::vector<std::array<double, 3>> groups;                          // id, count, volume
};

inline ReadBack readBack(const std::string& file) {
  ReadBack r;
  const CommandResult run = runCommand(std::string(kPython) + " '" + DSCSEG_EXPORT_ROUNDTRIP_SCRIPT + "' '" + file + "'");
  r.exitCode = run.exitCode;
  r.output = run.output;
  std::istringstream in(run.output);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "points") ls >> r.points;
    else if (key == "tets") ls >> r.tets;
    else if (key == "mindet") ls >> r.minDet;
    else if (key == "coordsum") ls >> r.coordSum[0] >> r.coordSum[1] >> r.coordSum[2];
    else if (key == "triangles") ls >> r.triangles;
    else if (key == "surfvolume") ls >> r.surfaceVolume;
    else if (key == "group") {
      std::array<double, 3> g{};
      ls >> g[0] >> g[1] >> g[2];
      r.groups.push_back(g);
    } else if (key == "tet") {
      std::pair<std::string, std::array<double, 12>> t;
      ls >> t.first;
      for (double& x : t.second) ls >> x;
      r.tetList.push_back(t);
    }
  }
  return r;
}

// Signed volume of a closed triangle surface, by the divergence theorem.
template <typename Surface>
double enclosedVolume(const Surface& s) {
  double v = 0;
  for (const auto& t : s.triangles) {
    const auto& a = s.points[t[0]];
    const auto& b = s.points[t[1]];
    const auto& c = s.points[t[2]];
    v += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])) /
         6.0;
  }
  return v;
}

inline double phaseVolume(const TetMesh& mesh, int label) {
  double v = 0;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    if (mesh.labels[t] != label) continue;
    const auto& T = mesh.tets[t];
    v += det3(mesh.points[T[0]], mesh.points[T[1]], mesh.points[T[2]], mesh.points[T[3]]) / 6.0;
  }
  return v;
}

}  // namespace dsc::test
