// The built-in phantom layout: seven shapes with real geometry and topology, some
// touching so that junction lines (three phases meeting) exist:
//   0 block (box), 1 ball inside the block, 2 ball cutting into the block's +x face,
//   3 torus (genus 1), 4 box cutting into ball 2, 5 thin slab through the block and
//   its inner ball, sticking out of the block, 6 ball cutting the torus's inner rim.
// Positions are fractions of each axis's physical extent and sizes fractions of the
// smallest extent, so balls stay round in anisotropic volumes. The phase of each shape
// depends on N (see the table in DefaultPhantom.cxx): every phase 0..N-1 occurs and
// touching shapes differ in phase (for N = 2 the inner ball and ball 6 are background,
// i.e. a spherical cavity and a notch in the torus).
#pragma once

#include "dsc/phantom/Phantom.h"
#include "dsc/phantom/PhantomParameters.h"

namespace dsc {

// Validates the parameters (ParameterError) and builds the layout in their frame.
Phantom makeDefaultPhantom(const PhantomParameters& parameters);

}  // namespace dsc
