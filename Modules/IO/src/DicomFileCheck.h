// A structural check of a DICOM Part 10 file before GDCM reads it. GDCM asserts (and so
// aborts the process) on some truncated files, and reads others cut inside their pixel
// data as if whole; this walk over the data elements stops at the first one that runs
// past the end of the file.
#pragma once

#include <string>

namespace dsc::detail {

// "" when `path` is not a DICOM Part 10 file (no "DICM" at byte 128: GDCM decides; but
// a ".dcm" file shorter than the 132-byte preamble is reported as truncated) or
// when every data element, nested items included, fits in the file and native pixel data
// holds rows x columns x frames x samples x bits allocated; otherwise what is wrong, e.g.
// "truncated: element (7FE0,0010) needs 131072 bytes, 4200 remain". Reads the file once.
std::string dicomStructureProblem(const std::string& path);

}  // namespace dsc::detail
