// The ITK filters' boundary: an itk::Image as the library's ITK-free volume (geometry
// and voxels copied), and back.
#pragma once

#include <algorithm>

#include <itkImage.h>
#include <itkImageRegionConstIterator.h>

#include "dsc/image/Volume.h"

namespace itk::dsc_detail {

template <typename TImage>
::dsc::FloatVolume toFloatVolume(const TImage& image) {
  ::dsc::FloatVolume v;
  const auto region = image.GetLargestPossibleRegion();
  for (unsigned a = 0; a < 3; ++a) {
    v.geometry.size[a] = static_cast<int>(region.GetSize()[a]);
    v.geometry.spacing[a] = image.GetSpacing()[a];
    v.geometry.origin[a] = image.GetOrigin()[a];
    for (unsigned b = 0; b < 3; ++b) v.geometry.direction[a * 3 + b] = image.GetDirection()(a, b);
  }
  v.voxels.reserve(v.geometry.voxelCount());
  for (ImageRegionConstIterator<TImage> it(&image, region); !it.IsAtEnd(); ++it)
    v.voxels.push_back(static_cast<float>(it.Get()));
  return v;
}

// Fills `out` (its information already set to the volume's grid) with the voxels.
inline void copyVoxels(const ::dsc::FloatVolume& volume, Image<float, 3>& out) {
  out.SetBufferedRegion(out.GetLargestPossibleRegion());
  out.Allocate();
  std::copy(volume.voxels.begin(), volume.voxels.end(), out.GetBufferPointer());
}

}  // namespace itk::dsc_detail
