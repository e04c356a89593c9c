// The ITK filters' boundary: an itk::Image as the library's ITK-free volume (geometry
// and voxels copied), and back.
#pragma once

#include <algorithm>
#include <type_traits>

#include <itkImage.h>
#include <itkImageRegionConstIterator.h>

#include "dsc/HugePages.h"
#include "dsc/image/Volume.h"

namespace itk::dsc_detail {

// The image's grid: size, spacing, origin and direction.
template <typename TImage>
::dsc::ImageGeometry geometryOf(const TImage& image) {
  ::dsc::ImageGeometry g;
  const auto region = image.GetLargestPossibleRegion();
  for (unsigned a = 0; a < 3; ++a) {
    g.size[a] = static_cast<int>(region.GetSize()[a]);
    g.spacing[a] = image.GetSpacing()[a];
    g.origin[a] = image.GetOrigin()[a];
    for (unsigned b = 0; b < 3; ++b) g.direction[a * 3 + b] = image.GetDirection()(a, b);
  }
  return g;
}

template <typename TImage>
::dsc::FloatVolume toFloatVolume(const TImage& image) {
  ::dsc::FloatVolume v;
  v.geometry = geometryOf(image);
  const auto region = image.GetLargestPossibleRegion();
  ::dsc::resizeOnHugePages(v.voxels, v.geometry.voxelCount());
  // A plain image held whole: its buffer is in our order (x fastest). Adaptors convert
  // their pixels on access, so they go through the iterator.
  if constexpr (std::is_same_v<TImage, Image<typename TImage::PixelType, 3>>) {
    if (image.GetBufferedRegion() == region) {
      const auto* buffer = image.GetBufferPointer();
      std::transform(buffer, buffer + v.voxels.size(), v.voxels.begin(), [](auto x) { return static_cast<float>(x); });
      return v;
    }
  }
  std::size_t n = 0;
  for (ImageRegionConstIterator<TImage> it(&image, region); !it.IsAtEnd(); ++it) v.voxels[n++] = static_cast<float>(it.Get());
  return v;
}

// Fills `out` (its information already set to the volume's grid) with the voxels.
inline void copyVoxels(const ::dsc::FloatVolume& volume, Image<float, 3>& out) {
  out.SetBufferedRegion(out.GetLargestPossibleRegion());
  out.Allocate();  // not initialised: the copy is the first touch, on huge pages
  ::dsc::adviseHugePages(out.GetBufferPointer(), volume.voxels.size() * sizeof(float));
  std::copy(volume.voxels.begin(), volume.voxels.end(), out.GetBufferPointer());
}

}  // namespace itk::dsc_detail
