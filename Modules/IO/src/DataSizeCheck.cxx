#include "DataSizeCheck.h"

#include <zlib.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "HeaderText.h"
#include "dsc/Error.h"

namespace dsc::detail {

namespace {

namespace fs = std::filesystem;

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

[[noreturn]] void truncated(const std::string& path, std::uint64_t have, std::uint64_t need) {
  throw InputError(path + ": truncated: " + std::to_string(have) + " bytes of voxel data where the header announces " +
                   std::to_string(need));
}

// The NIfTI header's offset of the voxel data (NIfTI-1 or -2, either byte order), from
// its first 540 bytes; 0 when they are not a NIfTI header.
std::uint64_t niftiOffset(const unsigned char* h, std::size_t n) {
  auto u32 = [&](std::size_t at, bool swap) {
    std::uint32_t v;
    std::memcpy(&v, h + at, 4);
    return swap ? __builtin_bswap32(v) : v;
  };
  if (n < 348) return 0;
  for (bool swap : {false, true}) {
    if (u32(0, swap) == 348) {
      std::uint32_t bits = u32(108, swap);
      float offset;
      std::memcpy(&offset, &bits, 4);
      return offset > 0.0f ? static_cast<std::uint64_t>(offset) : 352;
    }
    if (n >= 540 && u32(0, swap) == 540) {
      std::uint64_t v;
      std::memcpy(&v, h + 168, 8);
      return swap ? __builtin_bswap64(v) : v;
    }
  }
  return 0;
}

void checkNifti(const std::string& path, std::uint64_t expected) {
  if (endsWith(path, ".gz")) {
    gzFile f = gzopen(path.c_str(), "rb");
    if (!f) return;  // the reader reports it
    std::vector<unsigned char> buffer(1 << 20);
    std::uint64_t total = 0, offset = 0;
    bool failed = false;
    while (true) {
      const int got = gzread(f, buffer.data(), static_cast<unsigned>(buffer.size()));
      if (got < 0) {
        failed = true;
        break;
      }
      if (total == 0 && got > 0) offset = niftiOffset(buffer.data(), static_cast<std::size_t>(got));
      if (got == 0) break;
      total += static_cast<std::uint64_t>(got);
    }
    int code = Z_OK;
    gzerror(f, &code);
    gzclose(f);
    if (failed || (code != Z_OK && code != Z_STREAM_END))
      throw InputError(path + ": truncated or corrupt gzip stream after " + std::to_string(total) + " bytes");
    if (offset > 0 && total < offset + expected) truncated(path, total > offset ? total - offset : 0, expected);
    return;
  }
  std::ifstream in(path, std::ios::binary);
  unsigned char header[540] = {};
  in.read(reinterpret_cast<char*>(header), sizeof header);
  const std::uint64_t offset = niftiOffset(header, static_cast<std::size_t>(in.gcount()));
  std::error_code ec;
  const std::uint64_t size = fs::file_size(path, ec);
  if (offset == 0 || ec) return;
  if (size < offset + expected) truncated(path, size > offset ? size - offset : 0, expected);
}

void checkMeta(const std::string& path, std::uint64_t expected) {
  const std::vector<HeaderField> fields = metaImageFields(readHeaderText(path));
  const HeaderField* dataField = findField(fields, "ElementDataFile");
  if (!dataField) return;
  const HeaderField* compressedField = findField(fields, "CompressedData");
  const HeaderField* sizeField = findField(fields, "CompressedDataSize");
  const bool compressed =
      compressedField && (compressedField->value == "True" || compressedField->value == "true" || compressedField->value == "1");
  const std::uint64_t compressedSize = sizeField ? std::strtoull(sizeField->value.c_str(), nullptr, 10) : 0;
  const std::uint64_t headerEnd = dataField->lineEnd;
  const std::string& dataFile = dataField->value;
  if (dataFile.empty() || dataFile.find(' ') != std::string::npos || dataFile.find('%') != std::string::npos ||
      dataFile.rfind("LIST", 0) == 0)
    return;  // lists and patterns: not checked here
  std::error_code ec;
  std::uint64_t available = 0;
  if (dataFile == "LOCAL" || dataFile == "Local" || dataFile == "local") {
    const std::uint64_t size = fs::file_size(path, ec);
    if (ec) return;
    available = size > headerEnd ? size - headerEnd : 0;
  } else {
    const fs::path data = fs::path(path).parent_path() / dataFile;
    available = fs::file_size(data, ec);
    if (ec) return;  // the detached-data check or the reader reports it
  }
  const std::uint64_t need = compressed ? compressedSize : expected;
  if (need > 0 && available < need) truncated(path, available, need);
}

}  // namespace

void requireCompleteData(const std::string& path, const std::string& format, std::uint64_t expectedBytes) {
  if (format == "NIfTI") checkNifti(path, expectedBytes);
  if (format == "MetaImage") checkMeta(path, expectedBytes);
}

}  // namespace dsc::detail
