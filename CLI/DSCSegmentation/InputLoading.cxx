#include "InputLoading.h"

#include <cmath>
#include <string>
#include <vector>

#include "dsc/Error.h"
#include "dsc/segmentation/Segmentation.h"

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
    in.initialLabels = readInitialLabels(options, in.rescaled.geometry, in.padding.found ? in.padding.padded
                                                                                        : std::vector<std::uint8_t>{});
  if (!options.info) {  // only --info reads the input units again; the geometry stays
    in.image.volume.voxels.clear();
    in.image.volume.voxels.shrink_to_fit();
  }
  return in;
}

LabelVolume readInitialLabels(const SegmentationOptions& options, const ImageGeometry& geometry,
                              const std::vector<std::uint8_t>& padded) {
  const std::string& path = options.initialLabels;
  ReadOptions read;
  read.spacing = options.spacing;  // as the input's
  const LoadedImage map = readImage(path, read);
  if (!sameGrid(map.volume.geometry, geometry) || map.volume.voxels.size() != geometry.voxelCount())
    throw InputError(path + ": the initial labels do not lie on the input's grid (size, spacing, origin, directions)");
  LabelVolume labels;
  labels.geometry = geometry;
  labels.voxels.resize(map.volume.voxels.size());
  for (std::size_t i = 0; i < labels.voxels.size(); ++i) {
    const float v = map.volume.voxels[i];
    if (!(v >= 0.0f && v <= 255.0f && v == std::floor(v)))
      throw InputError(path + ": voxel value " + std::to_string(v) + " is not a label (whole numbers 0..255)");
    labels.voxels[i] = static_cast<std::uint8_t>(v);
  }
  try {
    prepareInitialLabels(labels.voxels, padded, options.phases);
  } catch (const ParameterError& e) {
    throw InputError(path + ": " + e.what());
  }
  return labels;
}

}  // namespace dsc::cli
