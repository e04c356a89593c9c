// From a phantom description to the image and its ground-truth labels.
#pragma once

#include <vector>

#include "dsc/image/Volume.h"
#include "dsc/phantom/Phantom.h"
#include "dsc/phantom/PhantomParameters.h"

namespace dsc {

struct PhantomVolumes {
  FloatVolume image;   // intensities in [0,1]
  LabelVolume labels;  // ground truth, label k = k-th darkest phase; same geometry
};

// Samples `phantom` on `geometry`. Label of a voxel = labelAt(its centre). Intensity =
// mean of intensities[labelAt(q)] over supersampling^3 points q evenly spread inside
// the voxel (the centre when supersampling = 1), i.e. partial-volume mixing.
// intensities.size() must equal phantom.phaseCount(). O(#voxels * s^3 * #shapes).
PhantomVolumes rasterizePhantom(const Phantom& phantom, const ImageGeometry& geometry,
                                const std::vector<double>& intensities, int supersampling = 1);

// The phantom of parameters.layout (DefaultPhantom.h, ElectrodePhantom.h).
Phantom makePhantom(const PhantomParameters& parameters);

// The phantom of parameters.layout rasterised, blurred by a Gaussian of
// parameters.blurSigma mm, then noise of parameters.noiseVariance added and clipped to
// [0,1] (GaussianNoise.h). Deterministic for given parameters.
PhantomVolumes generatePhantom(const PhantomParameters& parameters);

}  // namespace dsc
