#include "DataSizeCheck.h"

#include <zlib.h>

#include <cmath>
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
      // niftilib reads a single-file image from byte 352 at the earliest, whatever the
      // header says (NaN and tiny values included).
      if (!(offset >= 352.0f && std::isfinite(offset))) return 352;
      return offset < 1e18f ? static_cast<std::uint64_t>(offset) : std::uint64_t{1000000000000000000};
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
    if (offset > 0 && (offset > total || total - offset < expected))
      truncated(path, total > offset ? total - offset : 0, expected);
    return;
  }
  std::ifstream in(path, std::ios::binary);
  unsigned char header[540] = {};
  in.read(reinterpret_cast<char*>(header), sizeof header);
  std::uint64_t offset = niftiOffset(header, static_cast<std::size_t>(in.gcount()));
  if (offset == 0) return;
  std::string data = path;
  if (endsWith(path, ".hdr")) {  // a header/image pair: the voxels are in the .img, from its start
    data = path.substr(0, path.size() - 4) + ".img";
    offset = 0;
  }
  std::error_code ec;
  const std::uint64_t size = fs::file_size(data, ec);
  if (ec) return;  // the reader reports a missing .img
  if (offset > size || size - offset < expected) truncated(path, size > offset ? size - offset : 0, expected);
}

// Whether the deflate stream (gzip or zlib wrapper) at `offset` of `file` ends properly:
// inflate reports Z_STREAM_END only after checking the trailer (CRC-32 and length for
// gzip, Adler-32 for zlib), so a file cut anywhere, even in its last bytes, fails.
bool deflateStreamEnds(const std::string& file, std::uint64_t offset, std::uint64_t* inflated = nullptr) {
  std::ifstream in(file, std::ios::binary);
  if (!in.seekg(static_cast<std::streamoff>(offset))) return false;
  z_stream z{};
  if (inflateInit2(&z, 15 + 32) != Z_OK) return true;  // zlib itself failed: leave it to the reader
  std::vector<unsigned char> input(1 << 16), output(1 << 18);
  int code = Z_OK;
  while (code == Z_OK) {
    if (z.avail_in == 0) {
      in.read(reinterpret_cast<char*>(input.data()), static_cast<std::streamsize>(input.size()));
      z.avail_in = static_cast<uInt>(in.gcount());
      z.next_in = input.data();
      if (z.avail_in == 0) break;  // the file ended inside the stream
    }
    z.avail_out = static_cast<uInt>(output.size());
    z.next_out = output.data();
    code = inflate(&z, Z_NO_FLUSH);
    if (code == Z_BUF_ERROR) code = Z_OK;  // no progress possible without more input
  }
  if (inflated) *inflated = static_cast<std::uint64_t>(z.total_out);
  inflateEnd(&z);
  return code == Z_STREAM_END;
}

[[noreturn]] void cutStream(const std::string& path) {
  throw InputError(path + ": truncated or corrupt compressed voxel data (the stream does not end properly)");
}

// The voxel data of a raw or gzip NRRD must hold what its header announces: NrrdIO
// allocates the whole volume before it finds the data short.
void checkNrrd(const std::string& path, std::uint64_t expected) {
  const std::string text = readHeaderText(path);
  const std::vector<HeaderField> fields = nrrdFields(text);
  const HeaderField* encoding = findField(fields, "encoding");
  const bool gzip = encoding && (encoding->value == "gzip" || encoding->value == "gz");
  const bool raw = encoding && encoding->value == "raw";
  if (!gzip && !raw) return;  // text encodings: not comparable by size
  if (findField(fields, "byte skip") || findField(fields, "byteskip") || findField(fields, "line skip") ||
      findField(fields, "lineskip"))
    return;
  std::string file = path;
  std::uint64_t offset = 0;
  const HeaderField* dataFile = findField(fields, "data file");
  if (!dataFile) dataFile = findField(fields, "datafile");
  if (dataFile) {
    const std::string& name = dataFile->value;
    if (name.empty() || name.find(' ') != std::string::npos || name.find('%') != std::string::npos ||
        name.rfind("LIST", 0) == 0)
      return;  // lists and patterns: not checked here
    const fs::path data = fs::path(path).parent_path() / name;
    std::error_code ec;
    if (!fs::is_regular_file(data, ec)) return;  // the detached-data check or the reader reports it
    file = data.string();
  } else {
    // Attached data start after the blank line that ends the header.
    std::size_t end = text.find("\n\n");
    const std::size_t crlf = text.find("\n\r\n");
    if (crlf != std::string::npos && (end == std::string::npos || crlf < end)) end = crlf + 1;
    if (end == std::string::npos) return;
    offset = end + 2;
  }
  if (raw) {
    std::error_code ec;
    const std::uint64_t size = fs::file_size(file, ec);
    if (ec) return;
    if (offset > size || size - offset < expected) truncated(path, size > offset ? size - offset : 0, expected);
    return;
  }
  std::uint64_t inflated = 0;
  if (!deflateStreamEnds(file, offset, &inflated)) cutStream(path);
  if (inflated < expected) truncated(path, inflated, expected);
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
  if (compressed) {
    const bool local = dataFile == "LOCAL" || dataFile == "Local" || dataFile == "local";
    const std::string file = local ? path : (fs::path(path).parent_path() / dataFile).string();
    if (!deflateStreamEnds(file, local ? headerEnd : 0)) cutStream(path);
  }
}

}  // namespace

void requireCompleteData(const std::string& path, const std::string& format, std::uint64_t expectedBytes) {
  if (format == "NIfTI") checkNifti(path, expectedBytes);
  if (format == "MetaImage") checkMeta(path, expectedBytes);
  if (format == "NRRD") checkNrrd(path, expectedBytes);
}

}  // namespace dsc::detail
