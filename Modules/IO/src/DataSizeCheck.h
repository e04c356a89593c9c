// Whether an image file holds all the voxel data its header announces. ITK's NIfTI and
// MetaImage readers return a volume from a truncated file without a word, the missing
// voxels being whatever memory held; NRRD's reader checks raw data by itself, but reads a
// gzip stream cut in its trailer.
#pragma once

#include <cstdint>
#include <string>

namespace dsc::detail {

// Throws InputError("<path>: truncated ...") when `path` (format as formatName names it:
// "NIfTI", "MetaImage" or "NRRD"; others pass) holds fewer bytes of voxel data than
// `expectedBytes` (the uncompressed image size): NIfTI .nii after its vox_offset, .nii.gz
// decompressed (the stream read once to its end), MetaImage after its header (or its
// data file), compressed MetaImage against its CompressedDataSize, raw NRRD after its
// header (or in its data file), gzip NRRD decompressed; and when a compressed stream
// (gzip NRRD, compressed MetaImage) does not end with its checked trailer. ITK's readers
// allocate the whole volume before they find the data short.
void requireCompleteData(const std::string& path, const std::string& format, std::uint64_t expectedBytes);

}  // namespace dsc::detail
