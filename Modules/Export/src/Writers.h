// The format writers behind writeMesh. Each takes a mesh that passed
// requireExportableMesh, its phases, and writes `path` (and its sibling files)
// atomically.
#pragma once

#include <string>
#include <vector>

#include "ExportPhases.h"
#include "dsc/export/MeshExport.h"
#include "dsc/TetMesh.h"

namespace dsc::detail {

using Phases = std::vector<ExportPhase>;

void writeVtu(const TetMesh& mesh, const Phases& phases, const std::string& path, const MeshExportOptions& options);
void writeVtkLegacy(const TetMesh& mesh, const std::string& path);
void writeGmsh(const TetMesh& mesh, const Phases& phases, const std::string& path, int version);
void writeAbaqus(const TetMesh& mesh, const Phases& phases, const std::string& path);
void writeMedit(const TetMesh& mesh, const std::string& path);
void writeTetGen(const TetMesh& mesh, const std::string& nodePath);
void writeFebio(const TetMesh& mesh, const Phases& phases, const std::string& path);
void writeXdmf(const TetMesh& mesh, const std::string& path, XdmfHeavyData data);

void writeSurfacesVtp(const TetMesh& mesh, const Phases& phases, const std::string& path, bool includeBoxFaces);
void writeSurfacesStl(const TetMesh& mesh, const Phases& phases, const std::string& path, bool includeBoxFaces,
                      bool binary);
void writeSurfacesObj(const TetMesh& mesh, const Phases& phases, const std::string& path, bool includeBoxFaces);

}  // namespace dsc::detail
