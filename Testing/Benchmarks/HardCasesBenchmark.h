// DSCSegmentationBenchmark hard [cases] [size]
//   cases  comma-separated: electrode, five (default both)
//          electrode  the electrode phantom (ElectrodePhantom.h), blur 0.4 voxel, noise
//                     variance 0.03, at size^3 (default 128)
//          five       the accuracy table's five phases at variance 0.1, noise seeds 1-5, at
//                     size^3 (default 100)
// Prints, per case: DSCSeg at its defaults beside multi-level Otsu, Gaussian smoothing +
// Otsu, curvature diffusion + Otsu and the best Potts model; DSCSeg's volume fractions,
// phase means, warnings and time.
#pragma once

namespace dsc::bench {

int hardCasesBenchmark(int argc, char** argv);

}  // namespace dsc::bench
