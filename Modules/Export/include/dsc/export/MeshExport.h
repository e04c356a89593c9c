// Writing a labelled tetrahedral mesh for the programs that use it: 3D Slicer and
// ParaView (.vtu, .vtk), Gmsh (.msh), Abaqus/CalculiX (.inp), Medit/MMG (.mesh), TetGen
// (.node/.ele), FEBio (.feb), dolfinx (.xdmf) and, as per-phase boundary surfaces,
// .vtp, .stl and .obj. Documentation/Exports.md describes what each file holds.
#pragma once

#include <string>
#include <vector>

#include "dsc/TetMesh.h"

namespace dsc {

enum class XdmfHeavyData {
  Hdf5,  // arrays in a sibling HDF5 file <stem>.h5 (what dolfinx expects; fast)
  Xml,   // arrays inline in the .xdmf as text (no HDF5 needed to read; large files)
};

struct MeshExportOptions {
  // Gmsh: 41 writes MSH 4.1 (current Gmsh), 22 writes MSH 2.2 (older tools). Others:
  // ParameterError.
  int mshVersion = 41;
  // .vtu: the string field-data array SPACE = "LPS" that tells 3D Slicer the coordinate
  // system (absent, Slicer assumes LPS and warns). Debian's meshio 5 cannot read a file
  // holding a string array: switch it off for such readers.
  bool slicerSpaceField = true;
  // .xdmf: where the arrays go.
  XdmfHeavyData xdmfData = XdmfHeavyData::Hdf5;
  // Surfaces (.vtp, .stl, .obj): include the faces on the mesh boundary, so that each
  // phase surface is closed when the mesh tiles a box; false gives interfaces only.
  bool includeBoxFaces = true;
  // .stl: binary (single-precision, the common form) or ASCII (full precision).
  bool binaryStl = true;
  // Format to write instead of the one the path's extension names, given as an
  // extension (".msh"); empty = from the path. Lets a caller write to a path without
  // an extension (a pipe, a device).
  std::string format;
};

// Writes `mesh` to `path` in the format its extension names (case-insensitive):
//   .vtu   VTK XML unstructured grid for 3D Slicer: cell arrays labels (int, active
//          scalars) and colors (RGBA, unsigned char), field data SPACE = "LPS"
//   .vtk   VTK legacy (version 4.2, binary), cell array labels, no SPACE
//   .msh   Gmsh MSH 4.1 (or 2.2), ASCII; one physical volume per phase, tag label + 1
//   .inp   Abaqus/CalculiX: *NODE, one *ELEMENT, TYPE=C3D4, ELSET=<PHASE> per phase
//   .mesh  Medit ASCII, tetrahedron ref = label
//   .node  TetGen: path.node and path.ele, region attribute = label
//   .feb   FEBio 4.0 XML, one element set, solid domain and placeholder material per phase
//   .xdmf  XDMF 3 (arrays in <stem>.h5 or inline), cell attribute labels
//   .vtp   boundary surface of every phase in one VTK XML polydata, cell array phase
//   .stl   boundary surface of each phase in <dir>/<stem>_<phase>.stl (path itself is
//          not written)
//   .obj   boundary surfaces of all phases, one group per phase
// Phase names come from mesh.phases (phaseOf), made into identifiers (letters, digits,
// '_'; unique). Every file is written to a temporary file in its directory and renamed
// into place when complete, so a failure leaves no partial output (a path naming an
// existing device or pipe is written directly).
// Throws ParameterError for an unsupported extension or option, or a malformed mesh (no
// tetrahedra, labels not one per tetrahedron or negative, indices out of range,
// non-finite points, a tetrahedron not positively oriented); OutputError("<file>:
// <problem>") when a file cannot be created or written (including a full disk).
void writeMesh(const TetMesh& mesh, const std::string& path, const MeshExportOptions& options = {});

// True if writeMesh supports the extension of `path` (a file name, or just ".msh").
bool isSupportedMeshExtension(const std::string& path);

// The extensions writeMesh supports, dot included, the volume formats (".vtu" first)
// before the surface formats.
std::vector<std::string> supportedMeshExtensions();

// The extensions writeMesh supports, for messages: ".vtu .vtk ... .xdmf, or .vtp .stl .obj
// for phase surfaces".
std::string supportedMeshExtensionsText();

}  // namespace dsc
