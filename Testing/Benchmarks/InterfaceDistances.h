// The interface-accuracy measure shared by DSCSurfaceDistanceBenchmark and
// DSCCgalMeshBenchmark: which labels' interfaces each mesh point lies on, and its
// distance to the phantom's true surfaces of those labels.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "dsc/TetMesh.h"
#include "dsc/phantom/Phantom.h"

namespace dsc::bench {

// Per point, bit k set when the point lies on a triangle shared by two tetrahedra of
// different labels, one of them k (labels below 32). `triangles` counts those triangles.
inline std::vector<unsigned> interfaceLabelBits(const TetMesh& m, long* triangles = nullptr) {
  struct Face {
    std::array<int, 3> v;
    int label;
  };
  std::vector<Face> faces;
  faces.reserve(4 * m.tets.size());
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (int skip = 0; skip < 4; ++skip) {
      Face f{{0, 0, 0}, m.labels[t]};
      int n = 0;
      for (int i = 0; i < 4; ++i)
        if (i != skip) f.v[static_cast<std::size_t>(n++)] = m.tets[t][static_cast<std::size_t>(i)];
      std::sort(f.v.begin(), f.v.end());
      faces.push_back(f);
    }
  std::sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) { return a.v < b.v; });
  std::vector<unsigned> bits(m.points.size(), 0u);
  long count = 0;
  for (std::size_t i = 0; i + 1 < faces.size(); ++i)
    if (faces[i].v == faces[i + 1].v && faces[i].label != faces[i + 1].label) {
      ++count;
      const unsigned pair = (1u << faces[i].label) | (1u << faces[i + 1].label);
      for (int v : faces[i].v) bits[static_cast<std::size_t>(v)] |= pair;
    }
  if (triangles) *triangles = count;
  return bits;
}

struct InterfaceDistances {
  // Per interface point: the smallest (headline) and the largest |signedDistance(p, k)|
  // over the labels k of its interface triangles (mm).
  std::vector<double> minRule, maxRule;
};

inline InterfaceDistances interfaceDistances(const std::vector<std::array<double, 3>>& points, const std::vector<unsigned>& bits,
                                             const Phantom& phantom) {
  InterfaceDistances d;
  for (std::size_t v = 0; v < points.size(); ++v) {
    if (!bits[v]) continue;
    double lo = INFINITY, hi = 0.0;
    for (int k = 0; k < phantom.phaseCount(); ++k)
      if (bits[v] & (1u << k)) {
        const double a = std::abs(phantom.signedDistance(points[v], k));
        lo = std::min(lo, a);
        hi = std::max(hi, a);
      }
    d.minRule.push_back(lo);
    d.maxRule.push_back(hi);
  }
  return d;
}

inline double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

// The q-quantile (lower nearest rank) of v.
inline double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

}  // namespace dsc::bench
