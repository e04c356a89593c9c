// Copies between dsc::Volume and itk::Image, geometry included: the one conversion for
// ITK-facing code (IO, the CLI's filter stage, ITK tests and benchmarks). It includes
// ITK headers: keep it out of ITK-free code.
#pragma once

#include <algorithm>

#include <itkImage.h>

#include "dsc/HugePages.h"
#include "dsc/image/Volume.h"

namespace dsc::detail {

template <typename T>
typename itk::Image<T, 3>::Pointer toItk(const Volume<T>& volume) {
  using ImageType = itk::Image<T, 3>;
  auto image = ImageType::New();
  typename ImageType::SizeType size;
  typename ImageType::SpacingType spacing;
  typename ImageType::PointType origin;
  typename ImageType::DirectionType direction;
  for (unsigned a = 0; a < 3; ++a) {
    size[a] = static_cast<itk::SizeValueType>(volume.geometry.size[a]);
    spacing[a] = volume.geometry.spacing[a];
    origin[a] = volume.geometry.origin[a];
    for (unsigned b = 0; b < 3; ++b) direction(a, b) = volume.geometry.direction[a * 3 + b];
  }
  image->SetRegions(size);
  image->SetSpacing(spacing);
  image->SetOrigin(origin);
  image->SetDirection(direction);
  image->Allocate();  // not initialised: the copy is the first touch, on huge pages
  adviseHugePages(image->GetBufferPointer(), volume.voxels.size() * sizeof(T));
  std::copy(volume.voxels.begin(), volume.voxels.end(), image->GetBufferPointer());
  return image;
}

template <typename T>
ImageGeometry geometryOf(const itk::Image<T, 3>& image) {
  ImageGeometry g;
  const auto size = image.GetLargestPossibleRegion().GetSize();
  for (unsigned a = 0; a < 3; ++a) {
    g.size[a] = static_cast<int>(size[a]);
    g.spacing[a] = image.GetSpacing()[a];
    g.origin[a] = image.GetOrigin()[a];
    for (unsigned b = 0; b < 3; ++b) g.direction[a * 3 + b] = image.GetDirection()(a, b);
  }
  return g;
}

// Copies the largest possible region; the image must be buffered entirely.
template <typename T>
Volume<T> fromItk(const itk::Image<T, 3>& image) {
  Volume<T> v;
  v.geometry = geometryOf(image);
  const T* buffer = image.GetBufferPointer();
  v.voxels.assign(buffer, buffer + v.geometry.voxelCount());
  return v;
}

}  // namespace dsc::detail
