// Loading the input as the segmentation needs it: read (with geometry) and rescale.
#pragma once

#include "SegmentationOptions.h"
#include "dsc/image/IntensityRescale.h"
#include "dsc/image/PaddingMask.h"
#include "dsc/io/ImageReader.h"

namespace dsc::cli {

struct LoadedInput {
  LoadedImage image;       // as read, in input units (HU for CT); voxels kept for --info only
  IntensityWindow window;  // input interval mapped onto [0,1]
  FloatVolume rescaled;    // intensities in [0,1], same geometry
  PaddingMask padding;     // the CT padding found (PaddingMask.h), left out of the window and the model
  LabelVolume initialLabels;  // --initial-labels, checked (empty without)
};

// Reads options.input (series UID and spacing override applied) and rescales it; a
// padding value (detectPadding) is left out of the rescaling window and maps to 0.
// Throws InputError / ParameterError with one-line messages naming the input.
LoadedInput loadInput(const SegmentationOptions& options);

// The label map of --initial-labels, read as the input is (--spacing), on its grid
// (sameGrid), made ready by prepareInitialLabels (whole values, 0..N-1 or 1..N, each label
// inside the model, N = --phases unless auto; `padded`: the CT padding, or empty).
// InputError naming the file.
LabelVolume readInitialLabels(const SegmentationOptions& options, const ImageGeometry& geometry,
                              const std::vector<std::uint8_t>& padded);

}  // namespace dsc::cli
