// A quick-look PNG of a segmentation: the three orthogonal mid-slices of the image with
// the label boundaries drawn on top. Headless (no render window); the public header
// exposes only dsc types.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "dsc/TetMesh.h"
#include "dsc/image/Volume.h"

namespace dsc {

// Writes one RGB PNG, (3 * panelSize + 4) x panelSize pixels: from left to right the
// axial (k = nz/2), coronal (j = ny/2) and sagittal (i = nx/2) mid-slices, separated by
// 2-pixel black gaps. Slices are taken along the voxel index axes (the direction matrix
// is ignored): axial shows i across and j down; coronal i across and k up; sagittal j
// across and k up. Each slice is resampled (bilinear intensity, nearest label) to fit a
// panelSize x panelSize panel with the physical spacing respected (aspect ratio kept,
// letterboxed on black). Intensity is greyscale, image01 clamped to [0, 1].
// A voxel of the slice whose label differs from one of its 4-neighbours in that slice is
// a boundary voxel; the panel pixels on its edges with such neighbours (all its pixels
// when a pixel covers at least a voxel) are drawn in the colour of the higher of the two
// labels: phases[label].rgba (alpha blends over the grey), or defaultPhaseColour(label)
// (dsc/export/PhasePalette.h) when phases has no entry for it.
// Throws ParameterError when image01 is empty or inconsistent, labels has another size,
// or panelSize is outside [16, 8192]; OutputError("<path>: <problem>") when the file
// cannot be written. The PNG goes to a temporary file in the same directory, renamed
// into place: on failure no partial file is left at (or next to) path.
void writePreviewPng(const FloatVolume& image01, const LabelVolume& labels,
                     const std::vector<PhaseInfo>& phases, const std::string& path,
                     int panelSize = 384);

// The grey values of the picture: the image's three mid-slices as above (axial, coronal,
// sagittal; clamped to [0, 1]), for a caller that releases the volume before its labels
// exist. ParameterError as above for an empty or inconsistent image.
struct PreviewImage {
  ImageGeometry geometry;
  std::array<std::vector<float>, 3> slices;
};
PreviewImage previewImage(const FloatVolume& image01);

// The same picture from those slices; ParameterError also when they do not match the geometry.
void writePreviewPng(const PreviewImage& image, const LabelVolume& labels,
                     const std::vector<PhaseInfo>& phases, const std::string& path,
                     int panelSize = 384);

}  // namespace dsc
