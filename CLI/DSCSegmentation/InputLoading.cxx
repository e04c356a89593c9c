#include "InputLoading.h"

#include <cmath>
#include <string>
#include <vector>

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
  if (!options.initialLabels.empty())
    in.initialLabels = readInitialLabels(options.initialLabels, in.rescaled.geometry, options.phases);
  if (!options.info) {  // only --info reads the input units again; the geometry stays
    in.image.volume.voxels.clear();
    in.image.volume.voxels.shrink_to_fit();
  }
  return in;
}

LabelVolume readInitialLabels(const std::string& path, const ImageGeometry& geometry, int phases) {
  const LoadedImage read = readImage(path);
  if (!(read.volume.geometry == geometry) || read.volume.voxels.size() != geometry.voxelCount())
    throw InputError(path + ": the initial labels do not share the input's geometry");
  LabelVolume labels;
  labels.geometry = geometry;
  labels.voxels.resize(read.volume.voxels.size());
  std::vector<std::size_t> count(255, 0);
  for (std::size_t i = 0; i < labels.voxels.size(); ++i) {
    const float v = read.volume.voxels[i];
    if (!(v >= 0.0f && v <= 254.0f && v == std::floor(v)))
      throw InputError(path + ": voxel value " + std::to_string(v) + " is not a label (whole numbers 0..254)");
    labels.voxels[i] = static_cast<std::uint8_t>(v);
    ++count[labels.voxels[i]];
  }
  int n = 0;
  while (n < 255 && count[static_cast<std::size_t>(n)] > 0) ++n;
  for (int l = n; l < 255; ++l)
    if (count[static_cast<std::size_t>(l)] > 0)
      throw InputError(path + ": label " + std::to_string(l) + " is on some voxel but label " + std::to_string(n) +
                       " on none; give labels 0..N-1");
  if (n < 2) throw InputError(path + ": one label only; a segmentation needs two phases");
  if (phases != kAutoPhases && phases != n)
    throw InputError(path + ": " + std::to_string(n) + " labels, not the " + std::to_string(phases) +
                     " phases of --phases");
  return labels;
}

}  // namespace dsc::cli
