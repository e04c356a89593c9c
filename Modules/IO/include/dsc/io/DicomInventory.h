// The DICOM series of a folder tree, found the way a batch needs them: every file
// below the root (any depth, symbolic links not followed) is walked by the project's
// own DICOM structure check, never by GDCM, so a broken or hostile file costs one
// "unreadable" note and nothing else. Non-DICOM files are ignored.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace dsc {

struct DicomSeriesRecord {
  // Identity (empty where a file does not say).
  std::string patientId, studyUid, seriesUid;  // (0010,0020), (0020,000D), (0020,000E)
  std::string description, modality, imageType;
  // The slices, sorted by path; their common size, in-plane spacing, slice gap (the
  // median distance of consecutive positions along the slice normal; 0 if unknown).
  std::vector<std::string> files;
  int rows = 0, columns = 0;
  std::array<double, 2> pixelSpacing{0.0, 0.0};
  double sliceGap = 0.0;
  // Whether a batch should segment it, and if not, why (one sentence).
  bool segment = true;
  std::string reason;
};

struct DicomInventoryParameters {
  std::size_t minSlices = 3;  // fewer slices are not a volume worth meshing
};

// Series by SeriesInstanceUID, in the order of their first file's path. A series is
// marked not to segment when: its ImageType is DERIVED or names a LOCALIZER or SCOUT;
// it has fewer than minSlices slices; its slices differ in rows or columns; a file of
// it fails the structure check (the file and its problem are named). Files without a
// SeriesInstanceUID form no series. Throws InputError if root is not a readable
// directory.
std::vector<DicomSeriesRecord> inventoryDicomTree(const std::string& root,
                                                  const DicomInventoryParameters& p = {});

}  // namespace dsc
