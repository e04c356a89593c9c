// Thin layers, the phantom of the thin-layer refinement: parallel planes tilted against
// the voxel grid (normal (1, 0.3, 0.2) in the frame of the image's axes) cut the box into
// slabs of phase 0 and phase 2 in turn, and between each two a layer of phase 1 that is
// 1, 2, 3 and 1.5 voxel lengths (the smallest spacing) thick, from the first to the last. With the
// default intensities (0 / 0.5 / 1) each layer is a membrane or a coating of a middle grey
// between a dark and a bright phase. The layers lie at -0.31, -0.125, 0.0625 and 0.25
// times the smallest side (in voxel lengths) from the box centre along the normal.
#pragma once

#include "dsc/phantom/Phantom.h"
#include "dsc/phantom/PhantomParameters.h"

namespace dsc {

// The thickness of each layer of phase 1 in voxel lengths, from the first to the last.
inline constexpr double kLayerThickness[4] = {1.0, 2.0, 3.0, 1.5};

// Validates the parameters (ParameterError; 3 phases) and builds the layout in their frame.
Phantom makeLayersPhantom(const PhantomParameters& parameters);

}  // namespace dsc
