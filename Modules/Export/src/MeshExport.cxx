#include "dsc/export/MeshExport.h"

#include <cctype>
#include <filesystem>
#include <iterator>

#include "ExportPhases.h"
#include "Writers.h"
#include "dsc/Error.h"

namespace dsc {
namespace {

// The volume mesh formats, then the surface formats from kFirstSurface on.
constexpr const char* kExtensions[] = {".vtu", ".vtk", ".msh", ".inp", ".mesh", ".node",
                                       ".feb", ".xdmf", ".vtp", ".stl", ".obj"};
constexpr std::size_t kFirstSurface = 8;

// The lower-case extension of a path's file name, dot included: "a/B.MSH" -> ".msh";
// ".msh" (a bare extension) -> ".msh".
std::string extensionOf(const std::string& path) {
  const std::string name = std::filesystem::path(path).filename().string();
  const auto dot = name.rfind('.');
  if (dot == std::string::npos) return {};
  std::string ext = name.substr(dot);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

bool isSupportedMeshExtension(const std::string& path) {
  const std::string ext = extensionOf(path);
  for (const char* e : kExtensions) {
    if (ext == e) return true;
  }
  return false;
}

std::vector<std::string> supportedMeshExtensions() {
  return {std::begin(kExtensions), std::end(kExtensions)};
}

std::string supportedMeshExtensionsText() {
  std::string text;
  for (std::size_t i = 0; i < std::size(kExtensions); ++i)
    text += (i == 0 ? "" : i == kFirstSurface ? ", or " : " ") + std::string(kExtensions[i]);
  return text + " for phase surfaces";
}

void writeMesh(const TetMesh& mesh, const std::string& path, const MeshExportOptions& options) {
  const std::string ext = extensionOf(options.format.empty() ? path : options.format);
  if (!isSupportedMeshExtension(ext)) {
    throw ParameterError(path + ": unsupported mesh format '" + (ext.empty() ? std::string("(no extension)") : ext) +
                         "' (use " + supportedMeshExtensionsText() + ")");
  }
  detail::requireExportableMesh(mesh, path);
  const std::vector<detail::ExportPhase> phases = detail::collectPhases(mesh);
  if (ext == ".vtu") {
    detail::writeVtu(mesh, phases, path, options);
  } else if (ext == ".vtk") {
    detail::writeVtkLegacy(mesh, path);
  } else if (ext == ".msh") {
    detail::writeGmsh(mesh, phases, path, options.mshVersion);
  } else if (ext == ".inp") {
    detail::writeAbaqus(mesh, phases, path);
  } else if (ext == ".mesh") {
    detail::writeMedit(mesh, path);
  } else if (ext == ".node") {
    detail::writeTetGen(mesh, path);
  } else if (ext == ".feb") {
    detail::writeFebio(mesh, phases, path);
  } else if (ext == ".xdmf") {
    detail::writeXdmf(mesh, path, options.xdmfData);
  } else if (ext == ".vtp") {
    detail::writeSurfacesVtp(mesh, phases, path, options.includeBoxFaces);
  } else if (ext == ".stl") {
    detail::writeSurfacesStl(mesh, phases, path, options.includeBoxFaces, options.binaryStl);
  } else {
    detail::writeSurfacesObj(mesh, phases, path, options.includeBoxFaces);
  }
}

}  // namespace dsc
