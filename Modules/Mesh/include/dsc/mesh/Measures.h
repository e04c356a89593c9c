// Measurements of a labelled complex: what the segmentation, the exports and the tests
// report. Free functions, each O(n) or O(n log n) over the complex.
#pragma once

#include <array>
#include <vector>

#include "dsc/mesh/Complex.h"

namespace dsc {

// Volume per label, indexed by label (size = largest label + 1).
std::vector<double> labelVolumes(const Complex& c);

struct InterfacePatch {
  Label a, b;  // a < b: the face between phases a and b (CGAL's ordered-pair convention)
  double area;
};
// Interface area per label pair, sorted by (a, b); box faces are not interfaces.
std::vector<InterfacePatch> interfaceAreas(const Complex& c);
double totalInterfaceArea(const Complex& c);

// Edges with three or more interface faces around them (triple lines).
struct JunctionEdge {
  Vertex a, b;
  int interfaceFaces;
};
std::vector<JunctionEdge> junctionEdges(const Complex& c);
double junctionLength(const Complex& c);
// The same from junctionEdges(c) found once, for callers that also want the lines below.
double junctionLength(const Complex& c, const std::vector<JunctionEdge>& edges);

// Junction (triple line) length per set of phases meeting there: for every junction edge
// of junctionEdges(), the distinct labels of the tetrahedra around it, sorted ascending
// (e.g. {0, 1, 2}: the triple-phase boundary of a fuel-cell electrode). An edge where
// components of only two labels meet (0|1|0|1 around it) has a two-label set. Sorted by
// label set (lexicographic); the lengths sum to junctionLength(c). O(n log n).
struct JunctionLine {
  std::vector<Label> labels;  // sorted, distinct, size >= 2
  double length;
};
std::vector<JunctionLine> junctionLengthsByLabels(const Complex& c);
std::vector<JunctionLine> junctionLengthsByLabels(const Complex& c, const std::vector<JunctionEdge>& edges);

// Face-connected components of each label's tetrahedra, indexed by label.
std::vector<int> componentsPerLabel(const Complex& c);

struct QualityStats {
  double minQuality = 0.0, meanQuality = 0.0;
  double minDihedral = 0.0, maxDihedral = 0.0, meanDihedral = 0.0;  // degrees
  std::array<long, 18> dihedralHistogram{};  // 10-degree bins over [0, 180]
  long tetrahedra = 0;
};
QualityStats qualityStats(const Complex& c);

}  // namespace dsc
