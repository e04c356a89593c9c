// From the engine's frame (spacing applied) to the input's physical LPS space: the mesh
// and the voxel labels as they leave the segmentation.
#pragma once

#include "dsc/TetMesh.h"
#include "dsc/image/Volume.h"
#include "dsc/mesh/Complex.h"
#include "dsc/segmentation/VoxelLabelling.h"

namespace dsc {

// Points become origin + direction * x (x already carries the spacing). A direction of
// negative determinant mirrors space, so two vertices of every tetrahedron are swapped
// to keep it positive. Dead elements are skipped; vertex numbering is dense.
TetMesh physicalTetMesh(const Complex& c, const ImageGeometry& geometry);

// The voxel labels as a label volume with the input's geometry.
LabelVolume labelVolumeOf(const VoxelLabelling& labels, const ImageGeometry& geometry);

}  // namespace dsc
