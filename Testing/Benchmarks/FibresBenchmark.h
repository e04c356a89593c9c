// DSCSegmentationBenchmark fibres [cases] [threads]
//   cases  comma-separated: laminate, weave (default both), filter512
//          laminate  DSCPhantom's laminate (LaminatePhantom.h), 128^3, noise variance
//                    0.01, supersampling 2: four ply directions (0, 45, 90, -45 degrees)
//                    and resin
//          weave     ../shared/data/puma/small_weave.tif against small_weave_tag.tif
//                    (resin/void and two tow directions), read with 1 mm voxels
//          filter512 the maps alone of a 512^3 laminate: time and peak memory (not in
//                    the default)
// Prints, per case: the orientation filter's time and the directions it found, how often
// the arg-max tells resin from fibre right (with a matrix phase), then the
// arg-max of its probability maps, the best Potts model on the maps and DSCSeg on the
// maps (defaults), each with its correct voxels, time and the pieces per phase (6- or
// face-connected components: speckle shows as many).
#pragma once

namespace dsc::bench {

int fibresBenchmark(int argc, char** argv);

}  // namespace dsc::bench
