// Which tetrahedron lies across each face of a mesh given as vertex quadruples: the one
// face table of the engine (Complex), of the FEM pass and of the phase surfaces, which
// work on a TetMesh.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "dsc/mesh/Handles.h"

namespace dsc {

// Local vertex indices of the face opposite local vertex i, ordered so that the face
// normal (right-hand rule) points out of a positively oriented tetrahedron.
inline constexpr int kFaceVertex[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

// Fills across[t][i] with the tetrahedron sharing face i of tet t (kNoIndex on the
// boundary, and for every face of a tet with alive[t] == 0 when `alive` is given);
// across is resized to tets.size(). Vertex indices must be below vertexCount. Returns
// false when a face is shared by more than two tetrahedra (across is then incomplete).
// Faces are bucketed by their smallest vertex (a counting sort of 4 bytes per face, not
// a sort of every face's record: on the lattice of a large image this bounds the peak
// memory), then matched within each bucket; the result does not depend on tet order
// beyond the pairing itself.
bool matchFaces(const std::vector<std::array<Index, 4>>& tets, std::size_t vertexCount,
                const std::vector<std::uint8_t>* alive, std::vector<std::array<Index, 4>>& across);

}  // namespace dsc
