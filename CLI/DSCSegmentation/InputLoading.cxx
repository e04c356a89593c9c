#include "InputLoading.h"

#include "dsc/Error.h"

namespace dsc::cli {

LoadedInput loadInput(const SegmentationOptions& options) {
  LoadedInput in;
  ReadOptions read;
  read.seriesUid = options.seriesUid;
  read.spacing = options.spacing;
  in.image = readImage(options.input, read);
  if (options.probability.empty()) {
    PaddingParameters padding;
    padding.declared = in.image.info.declaredPadding;
    in.padding = detectPadding(in.image.volume, padding);
  }
  try {
    if (in.padding.found) {  // the window of the voxels inside the model
      in.window = rescaleWindow(withPaddingRaised(in.image.volume, in.padding), options.rescale);
    } else {
      in.window = rescaleWindow(in.image.volume, options.rescale);
    }
  } catch (const InputError& e) {
    throw InputError(options.input + ": " + e.what());
  }
  in.rescaled = applyWindow(in.image.volume, in.window);
  {  // a window that clamps every voxel to one end leaves nothing to segment
    bool low = false, high = false, inside = false;
    for (float v : in.rescaled.voxels) {
      low = low || v <= 0.0f;
      high = high || v >= 1.0f;
      inside = inside || (v > 0.0f && v < 1.0f);
    }
    if (!inside && !(low && high))
      throw InputError(options.input + ": the window [" + std::to_string(in.window.low) + ", " +
                       std::to_string(in.window.high) + "] leaves no voxel inside it (the image spans other values)");
  }
  if (!options.info) {  // only --info reads the input units again; the geometry stays
    in.image.volume.voxels.clear();
    in.image.volume.voxels.shrink_to_fit();
  }
  return in;
}

}  // namespace dsc::cli
