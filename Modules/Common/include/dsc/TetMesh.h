// The labelled tetrahedral mesh as it leaves DSCSeg: physical LPS coordinates (mm),
// every tetrahedron positively oriented (det[p1-p0, p2-p0, p3-p0] > 0), one label per
// tetrahedron (0 = darkest phase). Free of ITK, VTK and the engine, so that every
// exporter and consumer depends on this one plain structure.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace dsc {

struct PhaseInfo {
  std::string name;                  // e.g. "bone"; default "phase_<k>"
  std::array<double, 4> rgba{1, 1, 1, 1};  // colour in [0, 1]
};

struct TetMesh {
  std::vector<std::array<double, 3>> points;  // LPS mm
  std::vector<std::array<int, 4>> tets;       // indices into points, positive orientation
  std::vector<int> labels;                    // one per tetrahedron
  std::vector<PhaseInfo> phases;              // indexed by label; may be shorter (defaults)
};

}  // namespace dsc
