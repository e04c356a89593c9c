// Test fixture: broken input files, written by hand so that no library "fixes" them.
#pragma once

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "TestSupport.h"

namespace dsc::test {

inline std::string rawFloats(const std::vector<float>& values) {
  std::string bytes(values.size() * sizeof(float), '\0');
  std::memcpy(bytes.data(), values.data(), bytes.size());
  return bytes;
}

// A raw little-endian float NRRD with the given sizes line and data.
inline std::string nrrd(const std::string& dimensionAndSizes, const std::string& data) {
  return "NRRD0004\ntype: float\n" + dimensionAndSizes + "\nencoding: raw\nendian: little\n\n" + data;
}

struct BadInputFiles {
  std::string textFile, truncatedNrrd, image2d, singleSlice, emptyImage, nanImage, infImage, noDicomDir;

  explicit BadInputFiles(const TempDir& dir) {
    textFile = dir.file("notes.txt");
    writeBytes(textFile, "this is not an image\n");
    truncatedNrrd = dir.file("truncated.nrrd");
    writeBytes(truncatedNrrd, nrrd("dimension: 3\nsizes: 10 10 10", rawFloats(std::vector<float>(300, 1.0f))));
    image2d = dir.file("slice2d.nrrd");
    writeBytes(image2d, nrrd("dimension: 2\nsizes: 10 10", rawFloats(std::vector<float>(100, 1.0f))));
    singleSlice = dir.file("single_slice.nrrd");
    writeBytes(singleSlice, nrrd("dimension: 3\nsizes: 10 10 1", rawFloats(std::vector<float>(100, 1.0f))));
    emptyImage = dir.file("empty.mha");
    writeBytes(emptyImage,
               "ObjectType = Image\nNDims = 3\nDimSize = 0 0 0\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n");
    std::vector<float> values(4 * 4 * 4, 0.5f);
    values[21] = std::numeric_limits<float>::quiet_NaN();
    nanImage = dir.file("nan.nrrd");
    writeBytes(nanImage, nrrd("dimension: 3\nsizes: 4 4 4", rawFloats(values)));
    values[21] = 0.5f;
    values[42] = -std::numeric_limits<float>::infinity();
    infImage = dir.file("inf.nrrd");
    writeBytes(infImage, nrrd("dimension: 3\nsizes: 4 4 4", rawFloats(values)));
    noDicomDir = dir.file("no_dicom");
    std::filesystem::create_directories(noDicomDir);
    writeBytes(noDicomDir + "/readme.txt", "no DICOM here\n");
  }
};

}  // namespace dsc::test
