// XDMF 3 for dolfinx/FEniCS and ParaView: one uniform grid "mesh" with the tetrahedra,
// the points and a cell attribute "labels". dolfinx reads it with
// XDMFFile.read_mesh(name="mesh") and read_meshtags(mesh, name="mesh"). The arrays go
// to a sibling HDF5 file (datasets /mesh/geometry, /mesh/topology, /mesh/labels) or,
// when HDF5 is unavailable or not wanted, inline as XML text.
#include <cstdint>
#include <filesystem>
#include <sstream>

#ifdef DSCSEG_HAVE_HDF5
#include <hdf5.h>
#endif

#include "NumberText.h"
#include "dsc/StagedFile.h"
#include "Writers.h"
#include "dsc/Error.h"

namespace dsc::detail {
namespace {

#ifdef DSCSEG_HAVE_HDF5
// Silences HDF5's own error printing for the scope (errors become OutputError) and
// restores the caller's handler afterwards.
class QuietHdf5 {
 public:
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietHdf5(const QuietHdf5&) = delete;
  QuietHdf5& operator=(const QuietHdf5&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

// Closes an HDF5 handle on scope exit; close() reports failure (a full disk shows
// when the file is closed and flushed).
class Handle {
 public:
  Handle(hid_t id, herr_t (*closer)(hid_t)) : id_(id), closer_(closer) {}
  ~Handle() { close(); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  bool close() {
    if (id_ < 0) return true;
    const herr_t r = closer_(id_);
    id_ = -1;
    return r >= 0;
  }

 private:
  hid_t id_;
  herr_t (*closer_)(hid_t);
};

void writeDataset(hid_t group, const char* name, hid_t type, int rank, const hsize_t* dims, const void* data,
                  const std::string& path) {
  Handle space(H5Screate_simple(rank, dims, nullptr), H5Sclose);
  if (!space.valid()) throw OutputError(path + ": HDF5 could not create a dataspace");
  Handle set(H5Dcreate2(group, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (!set.valid()) throw OutputError(path + ": HDF5 could not create dataset " + name);
  if (H5Dwrite(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0 || !set.close()) {
    throw OutputError(path + ": write failed (dataset " + std::string(name) + ")");
  }
}

void writeHdf5(const TetMesh& mesh, const std::string& writePath, const std::string& path) {
  QuietHdf5 quiet;
  std::vector<double> geometry;
  geometry.reserve(3 * mesh.points.size());
  for (const auto& p : mesh.points) geometry.insert(geometry.end(), p.begin(), p.end());
  std::vector<std::int64_t> topology;
  topology.reserve(4 * mesh.tets.size());
  for (const auto& t : mesh.tets) topology.insert(topology.end(), t.begin(), t.end());
  const std::vector<std::int32_t> labels(mesh.labels.begin(), mesh.labels.end());

  Handle file(H5Fcreate(writePath.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) throw OutputError(path + ": cannot create the file");
  Handle group(H5Gcreate2(file.get(), "mesh", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  if (!group.valid()) throw OutputError(path + ": HDF5 could not create group /mesh");
  const hsize_t gdims[2] = {mesh.points.size(), 3};
  writeDataset(group.get(), "geometry", H5T_NATIVE_DOUBLE, 2, gdims, geometry.data(), path);
  const hsize_t tdims[2] = {mesh.tets.size(), 4};
  writeDataset(group.get(), "topology", H5T_NATIVE_INT64, 2, tdims, topology.data(), path);
  const hsize_t ldims[1] = {mesh.labels.size()};
  writeDataset(group.get(), "labels", H5T_NATIVE_INT32, 1, ldims, labels.data(), path);
  if (!group.close() || H5Fflush(file.get(), H5F_SCOPE_GLOBAL) < 0 || !file.close()) {
    throw OutputError(path + ": write failed (disk full?)");
  }
}
#endif

// One DataItem; `body` holds the XML text of the values, or, for HDF5, the
// "file.h5:/dataset" reference.
void dataItem(std::ostream& out, const std::string& dims, const char* numberType, int precision, bool hdf5,
              const std::string& body) {
  out << "        <DataItem Dimensions=\"" << dims << "\" NumberType=\"" << numberType << "\" Precision=\""
      << precision << "\" Format=\"" << (hdf5 ? "HDF" : "XML") << "\">" << body << "</DataItem>\n";
}

}  // namespace

void writeXdmf(const TetMesh& mesh, const std::string& path, XdmfHeavyData data) {
  const bool hdf5 = data == XdmfHeavyData::Hdf5;
#ifndef DSCSEG_HAVE_HDF5
  if (hdf5) throw ParameterError(path + ": this build has no HDF5; write the XDMF arrays inline (XdmfHeavyData::Xml)");
#endif
  const std::filesystem::path h5Path = std::filesystem::path(path).replace_extension(".h5");
  const std::string h5Name = h5Path.filename().string();  // relative: the pair can be moved together
  const std::size_t n = mesh.points.size();
  const std::size_t t = mesh.tets.size();

  const auto produce = [&](std::ostream& out) {
    out << "<?xml version=\"1.0\"?>\n"
        << "<!-- DSCSeg labelled tetrahedral mesh, coordinates in mm (LPS) -->\n"
        << "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
        << "  <Domain>\n    <Grid Name=\"mesh\" GridType=\"Uniform\">\n"
        << "      <Topology TopologyType=\"Tetrahedron\" NumberOfElements=\"" << t << "\" NodesPerElement=\"4\">\n";
    std::ostringstream body;
    body.imbue(std::locale::classic());
    if (!hdf5) {
      body << '\n';
      for (const auto& tet : mesh.tets) body << tet[0] << ' ' << tet[1] << ' ' << tet[2] << ' ' << tet[3] << '\n';
    }
    dataItem(out, std::to_string(t) + " 4", "Int", 8, hdf5, hdf5 ? h5Name + ":/mesh/topology" : body.str());
    out << "      </Topology>\n      <Geometry GeometryType=\"XYZ\">\n";
    body.str("");
    if (!hdf5) {
      body << '\n';
      for (const auto& p : mesh.points) body << Shortest{p[0]} << ' ' << Shortest{p[1]} << ' ' << Shortest{p[2]} << '\n';
    }
    dataItem(out, std::to_string(n) + " 3", "Float", 8, hdf5, hdf5 ? h5Name + ":/mesh/geometry" : body.str());
    out << "      </Geometry>\n"
        << "      <Attribute Name=\"labels\" AttributeType=\"Scalar\" Center=\"Cell\">\n";
    body.str("");
    if (!hdf5) {
      body << '\n';
      for (int label : mesh.labels) body << label << '\n';
    }
    dataItem(out, std::to_string(t), "Int", 4, hdf5, hdf5 ? h5Name + ":/mesh/labels" : body.str());
    out << "      </Attribute>\n    </Grid>\n  </Domain>\n</Xdmf>\n";
  };

  if (!hdf5) {
    writeFileAtomically(path, produce);
    return;
  }
#ifdef DSCSEG_HAVE_HDF5
  // A device or pipe cannot have a sibling .h5 (nor can the .h5 be one): refuse before
  // anything is created.
  StagedFile xdmf(path);
  if (xdmf.direct()) throw OutputError(path + ": XDMF with HDF5 data must be a regular file (the .h5 goes beside it)");
  StagedFile h5(h5Path.string());
  if (h5.direct()) throw OutputError(h5.path() + ": HDF5 data can only be written to a regular file");
  writeHdf5(mesh, h5.writePath(), h5.path());
  xdmf.write(produce);
  h5.commit();  // the data first, so that an .xdmf never points at a missing .h5
  xdmf.commit();
#endif
}

}  // namespace dsc::detail
