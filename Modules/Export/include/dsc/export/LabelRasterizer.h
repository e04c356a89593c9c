// Sampling a labelled tetrahedral mesh back onto an image grid, e.g. to load the mesh
// as a label map in 3D Slicer or to compare it with a segmentation.
#pragma once

#include <cstddef>

#include "dsc/TetMesh.h"
#include "dsc/image/Volume.h"

namespace dsc {

struct LabelRasterization {
  LabelVolume labels;               // geometry as requested
  std::size_t uncoveredVoxels = 0;  // voxel centres inside no tetrahedron (set to 0)
};

// Each voxel centre (physical point origin + direction * (index .* spacing)) gets the
// label of the tetrahedron containing it. A centre on a face or edge shared by several
// tetrahedra (within a relative tolerance of 1e-10 in barycentric coordinates) gets the
// smallest of their labels, so the result does not depend on tetrahedron order.
// Centres no tetrahedron covers get 0 and are counted in uncoveredVoxels; as label 0 is
// also a phase, check that count. Cost O(#voxels + #tets): each tetrahedron visits
// only the voxels of its bounding box in index space.
// Throws ParameterError for a malformed mesh, a label outside [0, 255] (the label map
// is unsigned char) or an empty or degenerate geometry.
LabelRasterization rasterizeLabelsCounted(const TetMesh& mesh, const ImageGeometry& geometry);

// The label map alone (see rasterizeLabelsCounted).
LabelVolume rasterizeLabels(const TetMesh& mesh, const ImageGeometry& geometry);

}  // namespace dsc
