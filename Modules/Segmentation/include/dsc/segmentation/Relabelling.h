// Relabelling of tetrahedra (paper section 3.1): a tetrahedron takes the phase that
// lowers the total energy, the change of interface area included. The data term is a
// sum over sample points at about one per voxel inside the tetrahedron.
#pragma once

#include <vector>

#include "dsc/mesh/Complex.h"
#include "dsc/segmentation/DataTerm.h"

namespace dsc {

struct RelabelParameters {
  double alpha = 0.0;        // weight of the interface area (voxel units)
  double voxelLength = 1.0;  // cube root of the voxel volume
  bool interfaceOnly = true; // only tetrahedra with an interface vertex (where labels move)
};

// Sample points of a tetrahedron: about one per voxel volume, at least one.
void tetSamplePoints(const Complex& c, Tet t, double voxelVolume, std::vector<Vec3>& out);

// Mean data cost of every phase over each tetrahedron's samples, for all live tets, into
// cost[t * phases + k]. O(samples).
void tetMeanCosts(const Complex& c, const DataTerm& data, std::vector<double>& cost);

// Relabels tetrahedra in index order. Returns how many changed.
long relabelTets(Complex& c, const DataTerm& data, const RelabelParameters& p);

}  // namespace dsc
