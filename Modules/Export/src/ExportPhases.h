// What every writer needs to know about a mesh before writing it: that it is well
// formed, and which phases it holds, under which identifier, with which tetrahedra.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "dsc/TetMesh.h"

namespace dsc::detail {

struct ExportPhase {
  int label = 0;
  std::string name;             // identifier: [A-Za-z][A-Za-z0-9_]*, unique in the mesh
  std::array<double, 4> rgba{};
  std::vector<int> tets;        // indices into mesh.tets, increasing
};

// Throws ParameterError("<context>: <problem>") unless the mesh has tetrahedra, one
// non-negative label per tetrahedron, vertex indices in range and distinct, finite
// points and positively oriented tetrahedra. O(#points + #tets).
void requireExportableMesh(const TetMesh& mesh, const std::string& context);

// The phases present in the mesh (labels with at least one tetrahedron), by increasing
// label. Assumes requireExportableMesh passed.
std::vector<ExportPhase> collectPhases(const TetMesh& mesh);

// `name` made into an identifier that Abaqus, Gmsh, FEBio and file systems all accept:
// characters other than letters, digits and '_' become '_', and a name that does not
// start with a letter gets the prefix "phase_".
std::string phaseIdentifier(const std::string& name);

}  // namespace dsc::detail
