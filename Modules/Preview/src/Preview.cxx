#include "dsc/preview/Preview.h"


#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "dsc/Error.h"
#include "dsc/StagedFile.h"
#include "dsc/export/PhasePalette.h"

namespace dsc {
namespace {
namespace fs = std::filesystem;

constexpr int kGap = 2;

// One mid-slice, in display order: row 0 is the top row of the panel.
struct Slice {
  int nu = 0, nv = 0;        // columns, rows
  double su = 1, sv = 1;     // mm per column, per row
  std::vector<float> grey;   // nu * nv, row-major
  std::vector<unsigned char> label;
  float greyAt(int u, int v) const { return grey[static_cast<std::size_t>(v) * nu + u]; }
  int labelAt(int u, int v) const { return label[static_cast<std::size_t>(v) * nu + u]; }
};

// (u, v) of the slice whose index axis `axis` (2 axial, 1 coronal, 0 sagittal) is held at
// its middle -> voxel (i, j, k); k grows upwards on screen.
std::array<int, 3> sliceVoxel(const ImageGeometry& g, int axis, int u, int v) {
  const int nx = g.size[0], ny = g.size[1], nz = g.size[2];
  if (axis == 2) return {u, v, nz / 2};
  if (axis == 1) return {u, ny / 2, nz - 1 - v};
  return {nx / 2, u, nz - 1 - v};
}

// The slice's extent and spacing, without its values.
Slice sliceFrame(const ImageGeometry& g, int axis) {
  Slice s;
  s.nu = axis == 0 ? g.size[1] : g.size[0];
  s.nv = axis == 2 ? g.size[1] : g.size[2];
  s.su = axis == 0 ? g.spacing[1] : g.spacing[0];
  s.sv = axis == 2 ? g.spacing[1] : g.spacing[2];
  return s;
}

std::vector<float> greySlice(const FloatVolume& image, int axis) {
  const Slice s = sliceFrame(image.geometry, axis);
  std::vector<float> grey(static_cast<std::size_t>(s.nu) * s.nv);
  for (int v = 0; v < s.nv; ++v)
    for (int u = 0; u < s.nu; ++u) {
      const auto ijk = sliceVoxel(image.geometry, axis, u, v);
      const float value = image.voxels[image.linearIndex(ijk[0], ijk[1], ijk[2])];
      grey[static_cast<std::size_t>(v) * s.nu + u] = std::isfinite(value) ? std::clamp(value, 0.0f, 1.0f) : 0.0f;
    }
  return grey;
}

Slice labelledSlice(const PreviewImage& image, const LabelVolume& labels, int panel, int axis) {
  Slice s = sliceFrame(image.geometry, axis);
  s.grey = image.slices[static_cast<std::size_t>(panel)];
  s.label.resize(s.grey.size());
  for (int v = 0; v < s.nv; ++v)
    for (int u = 0; u < s.nu; ++u) {
      const auto ijk = sliceVoxel(image.geometry, axis, u, v);
      s.label[static_cast<std::size_t>(v) * s.nu + u] = labels.voxels[labels.linearIndex(ijk[0], ijk[1], ijk[2])];
    }
  return s;
}

constexpr int kPanelAxes[3] = {2, 1, 0};  // axial, coronal, sagittal

double unit(double c) { return std::isfinite(c) ? std::clamp(c, 0.0, 1.0) : 0.0; }

unsigned char toByte(double c) { return static_cast<unsigned char>(std::lround(unit(c) * 255.0)); }

// Renders `s` into the panel whose top-left pixel is column x0 of `rgb` (width `width`).
void renderPanel(const Slice& s, const std::vector<PhaseInfo>& phases, int panel, int x0, int width,
                 std::vector<unsigned char>& rgb) {
  const double physW = s.nu * s.su, physH = s.nv * s.sv;
  const double scale = panel / std::max(physW, physH);  // pixels per mm
  const double drawW = physW * scale, drawH = physH * scale;
  const double offX = 0.5 * (panel - drawW), offY = 0.5 * (panel - drawH);
  const double pxU = s.su * scale, pxV = s.sv * scale;  // pixels per voxel
  const double du = 1.0 / pxU, dv = 1.0 / pxV;          // voxels per pixel
  for (int y = 0; y < panel; ++y) {
    const double cy = y + 0.5 - offY;
    if (cy < 0 || cy >= drawH) continue;  // letterbox: stays black
    const double fv = cy / pxV;           // voxel units, [0, nv)
    const int iv = std::clamp(static_cast<int>(std::floor(fv)), 0, s.nv - 1);
    const double bv = std::clamp(fv - 0.5, 0.0, s.nv - 1.0);
    const int v0 = static_cast<int>(std::floor(bv)), v1 = std::min(v0 + 1, s.nv - 1);
    const double tv = bv - v0;
    for (int x = 0; x < panel; ++x) {
      const double cx = x + 0.5 - offX;
      if (cx < 0 || cx >= drawW) continue;
      const double fu = cx / pxU;
      const int iu = std::clamp(static_cast<int>(std::floor(fu)), 0, s.nu - 1);
      const double bu = std::clamp(fu - 0.5, 0.0, s.nu - 1.0);
      const int u0 = static_cast<int>(std::floor(bu)), u1 = std::min(u0 + 1, s.nu - 1);
      const double tu = bu - u0;
      const double grey = (1 - tv) * ((1 - tu) * s.greyAt(u0, v0) + tu * s.greyAt(u1, v0)) +
                          tv * ((1 - tu) * s.greyAt(u0, v1) + tu * s.greyAt(u1, v1));

      // Boundary: a 4-neighbour voxel with another label, and this pixel touches the
      // shared edge (always so when a pixel spans a voxel or more).
      const int own = s.labelAt(iu, iv);
      int edge = -1;
      auto consider = [&](int qu, int qv, bool touches) {
        if (qu < 0 || qv < 0 || qu >= s.nu || qv >= s.nv || !touches) return;
        const int other = s.labelAt(qu, qv);
        if (other != own) edge = std::max(edge, std::max(own, other));
      };
      consider(iu + 1, iv, fu + 0.5 * du >= iu + 1);
      consider(iu - 1, iv, fu - 0.5 * du <= iu);
      consider(iu, iv + 1, fv + 0.5 * dv >= iv + 1);
      consider(iu, iv - 1, fv - 0.5 * dv <= iv);

      std::array<double, 3> c{grey, grey, grey};
      if (edge >= 0) {
        const auto k = static_cast<std::size_t>(edge);
        const std::array<double, 4> rgba = k < phases.size() ? phases[k].rgba : defaultPhaseColour(edge);
        const double a = unit(rgba[3]);
        for (int ch = 0; ch < 3; ++ch) c[static_cast<std::size_t>(ch)] = a * unit(rgba[static_cast<std::size_t>(ch)]) + (1 - a) * grey;
      }
      const std::size_t at = 3 * (static_cast<std::size_t>(y) * width + static_cast<std::size_t>(x0 + x));
      for (std::size_t ch = 0; ch < 3; ++ch) rgb[at + ch] = toByte(c[ch]);
    }
  }
}

void validateGeometry(const ImageGeometry& g) {
  for (int a = 0; a < 3; ++a) {
    if (g.size[static_cast<std::size_t>(a)] <= 0)
      throw ParameterError("writePreviewPng: image size must be positive along every axis");
    const double sp = g.spacing[static_cast<std::size_t>(a)];
    if (!(std::isfinite(sp) && sp > 0)) throw ParameterError("writePreviewPng: image spacing must be finite and > 0");
  }
}

void validateImage(const FloatVolume& image) {
  const auto& g = image.geometry;
  validateGeometry(g);
  if (image.voxels.size() != g.voxelCount())
    throw ParameterError("writePreviewPng: image has " + std::to_string(image.voxels.size()) + " voxels, its size says " +
                         std::to_string(g.voxelCount()));
}

void validateLabels(const PreviewImage& image, const LabelVolume& labels, int panelSize) {
  const auto& g = image.geometry;
  validateGeometry(g);
  for (int p = 0; p < 3; ++p) {
    const Slice s = sliceFrame(g, kPanelAxes[p]);
    if (image.slices[static_cast<std::size_t>(p)].size() != static_cast<std::size_t>(s.nu) * s.nv)
      throw ParameterError("writePreviewPng: the preview slices do not match the image size");
  }
  const auto& ls = labels.geometry.size;
  if (ls != g.size)
    throw ParameterError("writePreviewPng: label volume is " + std::to_string(ls[0]) + "x" + std::to_string(ls[1]) + "x" +
                         std::to_string(ls[2]) + ", image is " + std::to_string(g.size[0]) + "x" +
                         std::to_string(g.size[1]) + "x" + std::to_string(g.size[2]));
  if (labels.voxels.size() != g.voxelCount())
    throw ParameterError("writePreviewPng: label volume has " + std::to_string(labels.voxels.size()) +
                         " voxels, its size says " + std::to_string(g.voxelCount()));
  if (panelSize < 16 || panelSize > 8192)
    throw ParameterError("writePreviewPng: panelSize " + std::to_string(panelSize) + " outside [16, 8192]");
}

std::vector<unsigned char> encodePng(const std::vector<unsigned char>& rgb, int width, int height,
                                     const std::string& path) {
  vtkNew<vtkImageData> image;
  image->SetDimensions(width, height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<unsigned char*>(image->GetScalarPointer());
  // VTK rows run bottom-up; ours top-down.
  const std::size_t row = 3 * static_cast<std::size_t>(width);
  for (int y = 0; y < height; ++y)
    std::memcpy(dst + static_cast<std::size_t>(height - 1 - y) * row, rgb.data() + static_cast<std::size_t>(y) * row, row);

  vtkNew<vtkPNGWriter> writer;
  writer->SetWriteToMemory(1);
  writer->SetInputData(image);
  writer->Write();
  vtkUnsignedCharArray* result = writer->GetResult();
  if (writer->GetErrorCode() != 0 || result == nullptr || result->GetNumberOfValues() == 0)
    throw OutputError(path + ": PNG encoding failed");
  const auto* bytes = result->GetPointer(0);
  return std::vector<unsigned char>(bytes, bytes + result->GetNumberOfValues());
}

// Writes `bytes` atomically (dsc::StagedFile). A preview goes to a regular file only:
// an existing device or pipe is refused rather than written directly.
void writeAtomically(const std::vector<unsigned char>& bytes, const std::string& path) {
  if (path.empty()) throw OutputError("(empty output path): no output file given");
  std::error_code ec;
  const fs::file_status status = fs::status(fs::path(path), ec);
  if (fs::exists(status) && !fs::is_regular_file(status) && !fs::is_directory(status))
    throw OutputError(path + ": exists and is not a regular file");
  writeFileAtomically(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  });
}

}  // namespace

PreviewImage previewImage(const FloatVolume& image01) {
  validateImage(image01);
  PreviewImage p;
  p.geometry = image01.geometry;
  for (int k = 0; k < 3; ++k) p.slices[static_cast<std::size_t>(k)] = greySlice(image01, kPanelAxes[k]);
  return p;
}

void writePreviewPng(const PreviewImage& image, const LabelVolume& labels, const std::vector<PhaseInfo>& phases,
                     const std::string& path, int panelSize) {
  validateLabels(image, labels, panelSize);
  const int width = 3 * panelSize + 2 * kGap, height = panelSize;
  std::vector<unsigned char> rgb(3 * static_cast<std::size_t>(width) * height, 0);
  for (int p = 0; p < 3; ++p)
    renderPanel(labelledSlice(image, labels, p, kPanelAxes[p]), phases, panelSize, p * (panelSize + kGap), width, rgb);
  writeAtomically(encodePng(rgb, width, height, path), path);
}

void writePreviewPng(const FloatVolume& image01, const LabelVolume& labels, const std::vector<PhaseInfo>& phases,
                     const std::string& path, int panelSize) {
  writePreviewPng(previewImage(image01), labels, phases, path, panelSize);
}

}  // namespace dsc
