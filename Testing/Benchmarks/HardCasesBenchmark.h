// DSCSegmentationBenchmark hard [cases] [size], hard ceiling [size] or hard blur [size]
//   cases  comma-separated: electrode, five, layers (default electrode,five)
//          electrode  the electrode phantom (ElectrodePhantom.h), blur 0.4 voxel, noise
//                     variance 0.03, at size^3 (default 128)
//          five       the accuracy table's five phases at variance 0.1, noise seeds 1-5, at
//                     size^3 (default 100)
//          layers     the layers phantom (LayersPhantom.h), noise variance 0.01 and 0.05, at size^3
//                     (default 96), at the defaults and with the thin-layer refinement
// Prints, per case: DSCSeg at its defaults beside multi-level Otsu, Gaussian smoothing +
// Otsu, curvature diffusion + Otsu and the best Potts model; DSCSeg's volume fractions,
// phase means, warnings and time.
// ceiling: the electrode (size^3, default 128) segmented from given starts, where the
// model's minimum near the right answer lies and how near DSCSeg's own starts come to it:
// from its own truth (segmentIntensityFromLabels) at blur 0.4 / alpha 0.1, edge default
// and 1.5 mm; alpha 0.03 at 1.5 and 1 mm; alpha 0.01 at 1.5 mm; without blur at alpha
// 0.03, 1.5 mm; from the curvature diffusion + Otsu labels at alpha 0.1 (default edge)
// and 0.03 (1.5 and 1 mm); from DSCSeg's own start at alpha 0.03 (1.5 and 1 mm); and in
// two stages, 1.5 mm and then 1 mm from the first stage's labels. Prints the initial
// mesh's share of right voxels (for the stages, the first stage's result's) and the run's.
// blur: the same with the model told of the 0.4-voxel blur (SegmentationParameters::
// blurSigma): from the truth at alpha 0.03, 1 mm; from DSCSeg's own start at the defaults
// and at alpha 0.03 (1.5 and 1 mm); and in two stages to 1 mm.
#pragma once

namespace dsc::bench {

int hardCasesBenchmark(int argc, char** argv);

}  // namespace dsc::bench
