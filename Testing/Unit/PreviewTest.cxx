// The quick-look PNG (Modules/Preview): size, layout, greyscale and boundary colours read
// back through VTK's PNG reader, letterboxing of anisotropic voxels, atomic failures.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "dsc/Error.h"
#include "dsc/export/PhasePalette.h"
#include "dsc/phantom/GeneratePhantom.h"
#include "dsc/preview/Preview.h"

namespace {
namespace fs = std::filesystem;

using Rgb = std::array<int, 3>;

struct Png {
  int width = 0, height = 0, components = 0;
  std::vector<Rgb> pixels;  // row-major, row 0 at the top
  Rgb at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

Png readPng(const std::string& path) {
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  Png png;
  int dims[3];
  image->GetDimensions(dims);
  png.width = dims[0];
  png.height = dims[1];
  png.components = image->GetNumberOfScalarComponents();
  for (int y = 0; y < png.height; ++y)
    for (int x = 0; x < png.width; ++x) {
      Rgb c{};
      for (int ch = 0; ch < 3 && ch < png.components; ++ch)
        c[static_cast<std::size_t>(ch)] =
            static_cast<int>(image->GetScalarComponentAsDouble(x, png.height - 1 - y, 0, ch));
      png.pixels.push_back(c);
    }
  return png;
}

Rgb toRgb(const std::array<double, 4>& rgba) {
  return {static_cast<int>(std::lround(rgba[0] * 255)), static_cast<int>(std::lround(rgba[1] * 255)),
          static_cast<int>(std::lround(rgba[2] * 255))};
}

struct TempDir {
  fs::path path;
  TempDir() {
    static int counter = 0;
    path = fs::temp_directory_path() /
           ("dscseg-preview-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::permissions(path, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(path, ec);
  }
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(path), fs::directory_iterator()));
  }
};

dsc::PhantomVolumes phantom(std::array<double, 3> spacing = {1, 1, 1}) {
  dsc::PhantomParameters p;
  p.size = {40, 40, 40};
  p.spacing = spacing;
  p.phases = 3;
  p.intensities = {0.2, 0.5, 0.9};  // background grey, not black: the letterbox is black
  return dsc::generatePhantom(p);
}

const std::vector<dsc::PhaseInfo> kPhases = {
    {"background", {0, 0, 1, 1}}, {"soft", {1, 0, 0, 1}}, {"bone", {0, 1, 0, 1}}};

// Pixels of panel p (0 axial, 1 coronal, 2 sagittal) having colour c.
int countInPanel(const Png& png, int panel, int p, const Rgb& c) {
  int n = 0;
  for (int y = 0; y < png.height; ++y)
    for (int x = p * (panel + 2); x < p * (panel + 2) + panel; ++x) n += png.at(x, y) == c;
  return n;
}

}  // namespace

TEST(Preview, LayoutGreyAndBoundaryColours) {
  const auto v = phantom();
  TempDir dir;
  const std::string path = (dir.path / "preview.png").string();
  constexpr int kPanel = 128;
  dsc::writePreviewPng(v.image, v.labels, kPhases, path, kPanel);
  ASSERT_TRUE(fs::is_regular_file(path));
  EXPECT_EQ(dir.entries(), 1u) << "temporary file left behind";

  const Png png = readPng(path);
  EXPECT_EQ(png.width, 3 * kPanel + 4);
  EXPECT_EQ(png.height, kPanel);
  EXPECT_EQ(png.components, 3);

  // The 2-pixel gaps are black.
  for (int y = 0; y < png.height; ++y)
    for (int x : {kPanel, kPanel + 1, 2 * kPanel + 2, 2 * kPanel + 3}) ASSERT_EQ(png.at(x, y), (Rgb{0, 0, 0}));

  std::map<Rgb, int> histogram;
  for (const auto& c : png.pixels) ++histogram[c];
  EXPECT_GE(histogram.size(), 5u);
  // Noise-free phantom: the three phase greys fill most of the picture.
  // (float intensities: allow one grey level of rounding).
  for (int grey : {51, 128, 230}) {
    int n = 0;
    for (int g = grey - 1; g <= grey + 1; ++g) n += histogram[Rgb{g, g, g}];
    EXPECT_GT(n, 100) << grey;
  }

  // Boundaries are drawn in the colour of the higher label: 1 (red) against the
  // background, 2 (green) against 0 or 1; label 0's blue is never a boundary colour.
  const Rgb red{255, 0, 0}, green{0, 255, 0}, blue{0, 0, 255};
  int redTotal = 0, greenTotal = 0;
  for (int p = 0; p < 3; ++p) {
    const int r = countInPanel(png, kPanel, p, red), g = countInPanel(png, kPanel, p, green);
    EXPECT_GT(r + g, 50) << "panel " << p << " has no boundaries";
    redTotal += r;
    greenTotal += g;
  }
  EXPECT_GT(redTotal, 50);
  EXPECT_GT(greenTotal, 50);
  EXPECT_EQ(histogram.count(blue), 0u);
  // Boundaries are thin lines, not filled regions.
  EXPECT_LT(redTotal + greenTotal, static_cast<int>(png.pixels.size()) / 4);

  // Overwriting an existing preview works and leaves no temporary file.
  dsc::writePreviewPng(v.image, v.labels, kPhases, path, kPanel);
  EXPECT_EQ(dir.entries(), 1u);
}

TEST(Preview, DefaultPanelSizeAndFallbackPalette) {
  const auto v = phantom();
  TempDir dir;
  const std::string path = (dir.path / "fallback.png").string();
  // Only label 0 has a colour: labels 1 and 2 take the default palette.
  dsc::writePreviewPng(v.image, v.labels, {kPhases[0]}, path);
  const Png png = readPng(path);
  EXPECT_EQ(png.width, 3 * 384 + 4);
  EXPECT_EQ(png.height, 384);
  std::map<Rgb, int> histogram;
  for (const auto& c : png.pixels) ++histogram[c];
  EXPECT_GT(histogram[toRgb(dsc::defaultPhaseColour(1))], 50);
  EXPECT_GT(histogram[toRgb(dsc::defaultPhaseColour(2))], 50);
}

TEST(Preview, AnisotropicSpacingIsLetterboxed) {
  // 40 x 40 x 40 voxels of 1 x 1 x 2 mm: the axial slice is square (fills its panel),
  // the coronal and sagittal slices are twice as tall as wide (black side bars).
  const auto v = phantom({1, 1, 2});
  TempDir dir;
  const std::string path = (dir.path / "aniso.png").string();
  constexpr int kPanel = 100;
  dsc::writePreviewPng(v.image, v.labels, kPhases, path, kPanel);
  const Png png = readPng(path);
  ASSERT_EQ(png.width, 3 * kPanel + 4);
  const Rgb black{0, 0, 0};
  for (int y = 0; y < kPanel; ++y) {
    // Axial: no letterbox, its corners are background grey.
    EXPECT_NE(png.at(0, y), black);
    EXPECT_NE(png.at(kPanel - 1, y), black);
    for (int p : {1, 2}) {
      const int x0 = p * (kPanel + 2);
      // Drawn width 50 of 100: columns [25, 75) drawn, the rest black.
      EXPECT_EQ(png.at(x0 + 24, y), black);
      EXPECT_EQ(png.at(x0 + 75, y), black);
      EXPECT_NE(png.at(x0 + 25, y), black);
      EXPECT_NE(png.at(x0 + 74, y), black);
    }
  }
}

TEST(Preview, UnwritablePathThrowsOutputErrorAndLeavesNoFile) {
  const auto v = phantom();
  TempDir dir;
  const fs::path missing = dir.path / "no-such-dir" / "preview.png";
  EXPECT_THROW(dsc::writePreviewPng(v.image, v.labels, kPhases, missing.string(), 32), dsc::OutputError);
  EXPECT_FALSE(fs::exists(missing));
  // A directory as the target.
  EXPECT_THROW(dsc::writePreviewPng(v.image, v.labels, kPhases, dir.path.string(), 32), dsc::OutputError);
  EXPECT_THROW(dsc::writePreviewPng(v.image, v.labels, kPhases, "", 32), dsc::OutputError);
  try {
    dsc::writePreviewPng(v.image, v.labels, kPhases, missing.string(), 32);
  } catch (const dsc::OutputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(missing.string() + ": ", 0), 0u) << e.what();
  }
  EXPECT_EQ(dir.entries(), 0u);

  // A read-only directory (root ignores permissions: skip that part then).
  if (::geteuid() != 0) {
    const fs::path ro = dir.path / "readonly";
    fs::create_directory(ro);
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
    const fs::path target = ro / "preview.png";
    EXPECT_THROW(dsc::writePreviewPng(v.image, v.labels, kPhases, target.string(), 32), dsc::OutputError);
    fs::permissions(ro, fs::perms::owner_all);
    EXPECT_TRUE(fs::is_empty(ro));
  }
}

TEST(Preview, InvalidInputThrowsParameterError) {
  const auto v = phantom();
  TempDir dir;
  const std::string path = (dir.path / "bad.png").string();
  dsc::PhantomParameters small;
  small.size = {40, 40, 20};
  small.phases = 3;
  const auto other = dsc::generatePhantom(small);
  EXPECT_THROW(dsc::writePreviewPng(v.image, other.labels, kPhases, path, 64), dsc::ParameterError);
  dsc::LabelVolume truncated = v.labels;
  truncated.voxels.pop_back();
  EXPECT_THROW(dsc::writePreviewPng(v.image, truncated, kPhases, path, 64), dsc::ParameterError);
  EXPECT_THROW(dsc::writePreviewPng(v.image, v.labels, kPhases, path, 0), dsc::ParameterError);
  EXPECT_THROW(dsc::writePreviewPng(dsc::FloatVolume{}, dsc::LabelVolume{}, kPhases, path, 64), dsc::ParameterError);
  dsc::PreviewImage cut = dsc::previewImage(v.image);
  cut.slices[1].pop_back();
  EXPECT_THROW(dsc::writePreviewPng(cut, v.labels, kPhases, path, 64), dsc::ParameterError);
  EXPECT_THROW(dsc::writePreviewPng(dsc::previewImage(v.image), other.labels, kPhases, path, 64), dsc::ParameterError);
  EXPECT_THROW(dsc::writePreviewPng(dsc::PreviewImage{}, dsc::LabelVolume{}, kPhases, path, 64), dsc::ParameterError);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(dir.entries(), 0u);
}

// The slices taken before the image is released give the picture of the image itself.
TEST(Preview, SlicesTakenAheadGiveTheSamePicture) {
  const auto v = phantom();
  TempDir dir;
  const std::string a = (dir.path / "a.png").string(), b = (dir.path / "b.png").string();
  dsc::writePreviewPng(v.image, v.labels, kPhases, a, 64);
  dsc::FloatVolume released = v.image;
  const dsc::PreviewImage slices = dsc::previewImage(released);
  released.voxels = {};
  dsc::writePreviewPng(slices, v.labels, kPhases, b, 64);
  const Png pa = readPng(a), pb = readPng(b);
  EXPECT_EQ(pa.width, pb.width);
  EXPECT_EQ(pa.height, pb.height);
  EXPECT_EQ(pa.pixels, pb.pixels);
}
