// Test fixture: small synthetic DICOM series written with ITK's GDCMImageIO.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace dsc::test {

struct SyntheticSeries {
  std::string seriesUid;
  std::string description = "synthetic";
  std::string imageType = "ORIGINAL\\PRIMARY\\AXIAL";
  std::string patientId;  // (0010,0020), not written when empty
  std::string studyUid = "1.2.826.0.1.3680043.2.1125.99.1";
  int columns = 8;
  int rows = 6;
  double pixelSpacing = 0.5;                // mm, rows and columns
  std::vector<std::array<double, 3>> positions;  // ImagePositionPatient per slice
  double rescaleIntercept = -1024.0;        // stored value = HU - intercept
  // Voxel values (HU) if set, instead of the ramp below.
  std::function<short(int i, int j, int k)> value;
  // PixelPaddingValue (HU; written as its stored value) and the columns that hold it.
  std::optional<int> paddingValue;
  int paddedColumns = 0;
};

// Evenly spaced positions (0, 0, z0 + k * dz).
std::vector<std::array<double, 3>> stackPositions(int slices, double dz, double z0 = 0.0);

// Writes one file per slice into `directory` (created if needed), file names prefixed
// by `prefix`. Voxel value (HU) at (i, j, slice k) = 10 * k + i - 500, or the padding
// value in the first paddedColumns columns.
void writeSyntheticSeries(const std::string& directory, const std::string& prefix, const SyntheticSeries& series);

// The value writeSyntheticSeries stores at (i, j, k).
inline float syntheticValue(int i, int /*j*/, int k) { return static_cast<float>(10 * k + i - 500); }

}  // namespace dsc::test
