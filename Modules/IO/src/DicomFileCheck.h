// A structural check of a DICOM file before GDCM reads it. GDCM asserts (and so aborts
// the process) on some truncated files, allocates what a hostile length field says in
// others, and reads files cut inside their pixel data as if whole; this walk over the
// data elements stops at the first one that runs past the end of the file.
#pragma once

#include <cstdint>
#include <map>
#include <string>

namespace dsc::detail {

struct DicomFileCheck {
  // A DICOM Part 10 file ("DICM" at byte 128), a ".dcm" file too short for one, a file
  // with the marker elsewhere in its first KB, or a dataset without preamble whose first
  // element is of group 0000 (a group length) or 0008. Only such files go to GDCM.
  bool dicom = false;
  // "" when every data element, nested items included, fits in the file and native
  // pixel data holds rows x columns x frames x samples x bits allocated; otherwise what
  // is wrong, e.g. "truncated: element (7FE0,0010) needs 131072 bytes, 4200 remain".
  std::string problem;
  // The identifying elements of the main dataset that the walk met before any problem
  // (DicomFileCheck::kIdentity), as text: trailing spaces and NULs removed, US values
  // in decimal, at most 1024 characters.
  std::map<std::uint32_t, std::string> values;
  static const std::uint32_t kIdentity[];
  static const std::size_t kIdentityCount;
};

// Reads the first kilobyte of the file, and the rest only when the file is DICOM.
DicomFileCheck checkDicomFile(const std::string& path);

}  // namespace dsc::detail
