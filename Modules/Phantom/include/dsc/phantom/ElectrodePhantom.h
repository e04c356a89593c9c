// An electrode-like microstructure, the hard case of a three-phase segmentation: dark
// pores (phase 0, about 45 % of the volume), particles of a middle grey (phase 1, about
// 40 %), and a bright binder network (phase 2, about 15 %) that coats every particle with
// a layer one to three voxel lengths thick and joins the particles where they come close.
// With the default intensities (0.15 / 0.55 / 0.85), a blur of 0.4 voxel and noise of
// variance 0.03, the particles and the network are 1.7 noise sigmas apart.
//
// Balls of radius 6.4-10.2 voxel lengths (the smallest spacing), placed at random (a fixed stream, so
// the layout depends on the geometry only, not on the noise seed) with overlaps of up to
// 15 % of their radii; each is painted twice, first enlarged by its coating, then itself,
// so that the cores of all particles stay on top of every coating.
#pragma once

#include "dsc/phantom/Phantom.h"
#include "dsc/phantom/PhantomParameters.h"

namespace dsc {

// Validates the parameters (ParameterError; 3 phases) and builds the layout in their frame.
Phantom makeElectrodePhantom(const PhantomParameters& parameters);

}  // namespace dsc
