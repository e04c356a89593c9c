// A fibre-composite laminate, the phantom of the orientation-filter segmentation: four
// plies stacked along the third axis with their fibres at 0, 45, 90 and -45 degrees in
// the plane of the first two axes (from the first toward the second), separated by
// resin layers three voxel lengths thick, with a few resin pockets inside the plies.
// Fibres are cylinders of radius 1.5 voxel lengths on a hexagonal pattern of pitch 4
// (a fibre volume fraction of about 0.5 in a ply), slightly jittered, with the first and
// the last row touching the ply's faces: a ply is the envelope of its fibres. All fibres have one
// grey value, all resin another, so only orientation tells the plies apart.
//
// Labels (the ground truth, per voxel centre): 0 resin (layers and pockets), 1..4 the
// plies of 0, 45, 90 and -45 degrees, fibres and the resin between them alike.
// Intensities: parameters.intensities = {resin, fibre} (default 0.3, 0.7); with
// supersampling, the mean over the voxel's samples (partial volume of the fibres).
// The layout depends on the geometry only, not on the noise seed.
#pragma once

#include "dsc/phantom/GeneratePhantom.h"
#include "dsc/phantom/PhantomParameters.h"

namespace dsc {

// The angle of each ply's fibres in degrees, in label order (label k + 1).
inline constexpr double kLaminatePlyAngles[4] = {0.0, 45.0, 90.0, -45.0};

// The labels and the image before blur and noise. Validates the parameters
// (ParameterError; 5 phases, 2 intensities).
PhantomVolumes rasterizeLaminate(const PhantomParameters& parameters);

}  // namespace dsc
