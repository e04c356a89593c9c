#include "TiffPageCheck.h"

#include <cstdint>
#include <fstream>
#include <set>

namespace dsc::detail {

namespace {

struct Page {
  std::uint64_t width = 0, height = 0, samples = 1, bits = 1, format = 1;  // format 1 unsigned, 2 signed, 3 float
  bool operator!=(const Page& o) const {
    return width != o.width || height != o.height || samples != o.samples || bits != o.bits || format != o.format;
  }
};

std::string describe(const Page& p) {
  const char* kind = p.format == 3 ? "float" : p.format == 2 ? "signed" : "unsigned";
  return std::to_string(p.width) + "x" + std::to_string(p.height) + ", " + std::to_string(p.bits) + "-bit " + kind +
         (p.samples > 1 ? ", " + std::to_string(p.samples) + " samples" : "");
}

// Bytes per value of a TIFF field type (unknown types count as one byte).
std::uint64_t typeSize(std::uint64_t type) {
  switch (type) {
    case 3: case 8: return 2;                    // SHORT, SSHORT
    case 4: case 9: case 11: case 13: return 4;  // LONG, SLONG, FLOAT, IFD
    case 5: case 10: case 12: case 16: case 17: case 18: return 8;  // RATIONAL, DOUBLE, LONG8, IFD8
    default: return 1;                           // BYTE, ASCII, SBYTE, UNDEFINED
  }
}

}  // namespace

std::string tiffPageProblem(const std::string& path) {
  // Only the directories are read (a seek each), not the pixel data.
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return "";
  const std::uint64_t size = static_cast<std::uint64_t>(in.tellg());
  if (size < 8) return "";
  auto bytesAt = [&](std::uint64_t at, int n, unsigned char* out) {
    in.clear();
    in.seekg(static_cast<std::streamoff>(at));
    in.read(reinterpret_cast<char*>(out), n);
  };
  unsigned char order[2];
  bytesAt(0, 2, order);
  const bool little = order[0] == 'I' && order[1] == 'I', big = order[0] == 'M' && order[1] == 'M';
  if (!little && !big) return "";
  // Callers check that [at, at + bytes) lies in the file.
  auto get = [&](std::uint64_t at, int bytes) -> std::uint64_t {
    unsigned char b[8] = {};
    bytesAt(at, bytes, b);
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= little ? std::uint64_t{b[i]} << (8 * i) : std::uint64_t{b[i]} << (8 * (bytes - 1 - i));
    return v;
  };
  struct Bytes {
    std::uint64_t n;
    std::uint64_t size() const { return n; }
  } d{size};
  const std::uint64_t magic = get(2, 2);
  if (magic != 42 && magic != 43) return "";
  const bool bigTiff = magic == 43;
  if (bigTiff && d.size() < 16) return "truncated: no first page directory";
  const int countBytes = bigTiff ? 8 : 2, entryBytes = bigTiff ? 20 : 12, offsetBytes = bigTiff ? 8 : 4;
  std::uint64_t ifd = bigTiff ? get(8, 8) : get(4, 4);
  std::set<std::uint64_t> seen;
  Page first;
  for (int page = 0; ifd != 0; ++page) {
    if (!seen.insert(ifd).second) return "page " + std::to_string(page) + " repeats an earlier directory (a loop)";
    if (ifd + static_cast<std::uint64_t>(countBytes) > d.size())
      return "truncated: page " + std::to_string(page) + " lies beyond the end of the file";
    const std::uint64_t entries = get(ifd, countBytes);
    const std::uint64_t end = ifd + countBytes + entries * entryBytes + offsetBytes;
    if (end > d.size()) return "truncated: page " + std::to_string(page) + "'s directory runs past the end of the file";
    Page p;
    // Where the strip (or tile) offsets and byte counts are: {first value, count, type}.
    struct Array {
      std::uint64_t at = 0, count = 0, type = 0;
    } offsets, counts;
    for (std::uint64_t e = 0; e < entries; ++e) {
      const std::uint64_t at = ifd + countBytes + e * entryBytes;
      const std::uint64_t tag = get(at, 2), type = get(at + 2, 2);
      const std::uint64_t count = get(at + 4, bigTiff ? 8 : 4);
      // The values are in the entry when they fit, else at an offset stored there.
      const std::uint64_t inlineAt = at + 4 + (bigTiff ? 8 : 4);
      const std::uint64_t bytes = count * typeSize(type);
      const bool outside = bytes > static_cast<std::uint64_t>(offsetBytes);
      const std::uint64_t valuesAt = outside ? get(inlineAt, offsetBytes) : inlineAt;
      if (count > d.size() || (outside && (valuesAt > d.size() || bytes > d.size() - valuesAt)))
        return "truncated: page " + std::to_string(page) + "'s tag " + std::to_string(tag) +
               " has values beyond the end of the file";
      if (tag == 273 || tag == 324) offsets = {valuesAt, count, type};
      if (tag == 279 || tag == 325) counts = {valuesAt, count, type};
      // The first value, stored in the entry (SHORT or LONG; LONG8 in BigTIFF).
      const std::uint64_t valueAt = inlineAt;
      const std::uint64_t value = type == 3 ? get(valueAt, 2) : type == 16 ? get(valueAt, 8) : get(valueAt, 4);
      if (tag == 256) p.width = value;
      if (tag == 257) p.height = value;
      if (tag == 258) p.bits = value;  // the first sample's bits (scalar images: the only one)
      if (tag == 277) p.samples = value;
      if (tag == 339) p.format = value;
    }
    // Every strip of pixel data must lie in the file: libtiff reads a cut one as zeros.
    if (offsets.count != counts.count)
      return "page " + std::to_string(page) + " has " + std::to_string(offsets.count) + " strip offsets and " +
             std::to_string(counts.count) + " strip sizes";
    for (std::uint64_t k = 0; k < offsets.count; ++k) {
      const int ob = static_cast<int>(typeSize(offsets.type)), cb = static_cast<int>(typeSize(counts.type));
      const std::uint64_t start = get(offsets.at + k * ob, ob), length = get(counts.at + k * cb, cb);
      if (start > d.size() || length > d.size() - start)
        return "truncated: page " + std::to_string(page) + "'s pixel data run past the end of the file";
    }
    if (p.bits != 8 && p.bits != 16 && p.bits != 32 && p.bits != 64)
      return "page " + std::to_string(page) + " has " + std::to_string(p.bits) +
             "-bit samples (bilevel or packed); convert the stack to 8, 16 or 32 bits";
    if (page == 0) first = p;
    else if (p != first)
      return "page " + std::to_string(page) + " is " + describe(p) + " where page 0 is " + describe(first) +
             " (pages of one volume must be alike)";
    ifd = get(end - offsetBytes, offsetBytes);
    if (page >= 65536) return "more than 65536 pages";
  }
  return "";
}

}  // namespace dsc::detail
