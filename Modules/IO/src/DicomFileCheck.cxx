#include "DicomFileCheck.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <vector>

namespace dsc::detail {

namespace {

constexpr std::uint32_t kUndefined = 0xFFFFFFFFu;
constexpr std::uint32_t kItem = 0xFFFEE000u, kItemEnd = 0xFFFEE00Du, kSequenceEnd = 0xFFFEE0DDu;
constexpr std::uint32_t kPixelData = 0x7FE00010u;
constexpr int kMaxDepth = 64;

struct Problem {
  std::string text;
};

std::string tagText(std::uint32_t tag) {
  char b[16];
  std::snprintf(b, sizeof b, "(%04X,%04X)", tag >> 16, tag & 0xFFFFu);
  return b;
}

// The VR an element must have where GDCM reads it as a fixed attribute, or nullptr.
const char* standardVr(std::uint32_t tag) {
  switch (tag) {
    case 0x0020000Du: case 0x0020000Eu: return "UI";        // Study/SeriesInstanceUID
    case 0x00200011u: case 0x00200013u: return "IS";        // SeriesNumber, InstanceNumber
    case 0x00200032u: case 0x00200037u: return "DS";        // ImagePosition/OrientationPatient
    case 0x00180050u: case 0x00280030u: return "DS";        // SliceThickness, PixelSpacing
    default: return nullptr;
  }
}

bool isIdentity(std::uint32_t tag) {
  return std::find(DicomFileCheck::kIdentity, DicomFileCheck::kIdentity + DicomFileCheck::kIdentityCount, tag) !=
         DicomFileCheck::kIdentity + DicomFileCheck::kIdentityCount;
}

class Walker {
 public:
  explicit Walker(const std::vector<unsigned char>& d, std::map<std::uint32_t, std::string>* values = nullptr)
      : d_(d), values_(values) {}

  std::uint16_t u16(std::size_t at) const { return static_cast<std::uint16_t>(d_[at] | (d_[at + 1] << 8)); }
  std::uint32_t u32(std::size_t at) const {
    return static_cast<std::uint32_t>(d_[at]) | (static_cast<std::uint32_t>(d_[at + 1]) << 8) |
           (static_cast<std::uint32_t>(d_[at + 2]) << 16) | (static_cast<std::uint32_t>(d_[at + 3]) << 24);
  }
  void need(std::size_t at, std::size_t bytes, std::uint32_t tag) const {
    if (at > d_.size() || bytes > d_.size() - at)
      throw Problem{"truncated: element " + tagText(tag) + " needs " + std::to_string(bytes) + " bytes, " +
                    std::to_string(at > d_.size() ? 0 : d_.size() - at) + " remain"};
  }

  // Walks elements from `at` to `end` (or to a delimiter when end is npos); returns the
  // position after the last one.
  std::size_t dataset(std::size_t at, std::size_t end, bool explicitVr, int depth) {
    if (depth > kMaxDepth) throw Problem{"sequences nested too deep"};
    const bool delimited = end == std::string::npos;
    if (delimited) end = d_.size();
    std::uint32_t previous = 0;
    bool first = true;
    while (at < end) {
      if (!delimited && depth == 0 && end - at < 8) {
        // GDCM reads them as an element and asserts (aborting the process).
        throw Problem{"truncated: " + std::to_string(end - at) + " bytes after element " + tagText(lastTag_) +
                      ", too few for another"};
      }
      need(at, 8, 0);
      const std::uint32_t tag = (static_cast<std::uint32_t>(u16(at)) << 16) | u16(at + 2);
      if (tag == kItemEnd || tag == kSequenceEnd) {
        if (!delimited) throw Problem{"a delimiter " + tagText(tag) + " inside an item of defined length"};
        return at + 8;
      }
      // The standard orders a dataset's elements by tag; GDCM misreads a file that
      // does not (a second copy of an element, a group length in the middle).
      if ((tag >> 16) != 0xFFFEu) {  // items of a sequence repeat their tag
        if (!first && tag <= previous)
          throw Problem{"element " + tagText(tag) + " after " + tagText(previous) + ": elements out of order"};
        first = false;
        previous = tag;
      }
      std::uint32_t length = 0;
      std::string vr;
      std::size_t value = 0;
      if (tag == kItem || !explicitVr || (tag >> 16) == 0xFFFEu) {
        length = u32(at + 4);
        value = at + 8;
      } else {
        vr = {static_cast<char>(d_[at + 4]), static_cast<char>(d_[at + 5])};
        const bool longForm = vr == "OB" || vr == "OD" || vr == "OF" || vr == "OL" || vr == "OV" || vr == "OW" ||
                              vr == "SQ" || vr == "SV" || vr == "UC" || vr == "UN" || vr == "UR" || vr == "UT" ||
                              vr == "UV";
        static const std::string kShortForm[] = {"AE", "AS", "AT", "CS", "DA", "DS", "DT", "FD", "FL", "IS", "LO",
                                                 "LT", "PN", "SH", "SL", "SS", "ST", "TM", "UI", "UL", "US"};
        // An unknown VR: readers disagree on its length field (GDCM takes 32 bits and
        // allocates whatever the next bytes say), so the file cannot be read one way.
        if (!longForm && std::find(std::begin(kShortForm), std::end(kShortForm), vr) == std::end(kShortForm))
          throw Problem{"element " + tagText(tag) + " has an unknown value representation"};
        if (longForm) {
          need(at, 12, tag);
          length = u32(at + 8);
          value = at + 12;
        } else {
          length = u16(at + 6);
          value = at + 8;
        }
      }
      if (length == kUndefined) {
        // A sequence of items (or encapsulated pixel data: items of fragments) up to its
        // delimiter; implicit-VR undefined lengths are sequences too.
        if (depth == 0) lastTag_ = tag;
        at = items(value, explicitVr, depth + 1, tag);
        continue;
      }
      need(value, length, tag);
      // The image pixel module's counts GDCM reads as one 16-bit value and asserts on
      // otherwise: samples per pixel, rows, columns, bits allocated/stored, high bit,
      // pixel representation.
      if (depth == 0 && (tag == 0x00280002u || tag == 0x00280010u || tag == 0x00280011u ||
                         (tag >= 0x00280100u && tag <= 0x00280103u)) &&
          (length != 2 || (explicitVr && vr != "US")))
        throw Problem{"element " + tagText(tag) + " must hold one US value, not " + std::to_string(length) +
                      " bytes" + (explicitVr ? " of VR " + vr : std::string())};
      // The elements GDCM sorts a series by (and its series identifier reads) are read as
      // attributes of their standard VR; GDCM asserts on another (InstanceNumber as AS).
      if (depth == 0 && explicitVr) {
        const char* want = standardVr(tag);
        if (want && vr != want)
          throw Problem{"element " + tagText(tag) + " has VR " + vr + ", not " + want};
      }
      if (depth == 0) lastTag_ = tag;
      if (depth == 0 && values_ && isIdentity(tag) && length <= 1024) {
        std::string text;
        if ((tag == 0x00280010u || tag == 0x00280011u) && length == 2) {
          text = std::to_string(u16(value));
        } else {
          text.assign(d_.begin() + static_cast<long>(value), d_.begin() + static_cast<long>(value + length));
          while (!text.empty() && (text.back() == '\0' || text.back() == ' ')) text.pop_back();
        }
        (*values_)[tag] = text;
      }
      if (tag == kPixelData) pixelBytes_ = length;
      if (vr == "SQ") dataset(value, value + length, explicitVr, depth + 1);  // items of defined length
      if (tag == 0x00280010u && length == 2) rows_ = u16(value);
      if (tag == 0x00280011u && length == 2) columns_ = u16(value);
      if (tag == 0x00280100u && length == 2) bitsAllocated_ = u16(value);
      if (tag == 0x00280002u && length == 2) samples_ = u16(value);
      if (tag == 0x00280008u) frames_ = std::atol(std::string(d_.begin() + value, d_.begin() + value + length).c_str());
      at = value + length;
    }
    if (delimited) throw Problem{"truncated: a sequence or item has no end"};
    return at;
  }

  // Items up to a sequence delimiter, each a dataset (or a pixel fragment) of defined or
  // undefined length.
  std::size_t items(std::size_t at, bool explicitVr, int depth, std::uint32_t owner) {
    if (depth > kMaxDepth) throw Problem{"sequences nested too deep"};
    while (true) {
      need(at, 8, owner);
      const std::uint32_t tag = (static_cast<std::uint32_t>(u16(at)) << 16) | u16(at + 2);
      const std::uint32_t length = u32(at + 4);
      if (tag == kSequenceEnd) return at + 8;
      if (tag != kItem) throw Problem{"element " + tagText(owner) + " holds " + tagText(tag) + " where an item belongs"};
      if (owner == kPixelData) {  // fragments: bytes, not datasets
        if (length == kUndefined) throw Problem{"a pixel data fragment of undefined length"};
        need(at + 8, length, owner);
        at += 8 + length;
        encapsulated_ = true;
        continue;
      }
      if (length == kUndefined) {
        at = dataset(at + 8, std::string::npos, explicitVr, depth + 1);
      } else {
        need(at + 8, length, owner);
        dataset(at + 8, at + 8 + length, explicitVr, depth + 1);
        at += 8 + length;
      }
    }
  }

  long rows_ = 0, columns_ = 0, bitsAllocated_ = 0, samples_ = 1, frames_ = 1;
  std::uint32_t lastTag_ = 0;  // of the dataset's last element so far
  std::int64_t pixelBytes_ = -1;
  bool encapsulated_ = false;

 private:
  const std::vector<unsigned char>& d_;
  std::map<std::uint32_t, std::string>* values_;
};

// The storage classes of images (CR, DX, CT, MR, US, SC, XA, NM, PET and their enhanced
// forms): Part 4's 1.2.840.10008.5.1.4.1.1.<n>[.<m>].
bool isImageStorage(const std::string& uid) {
  const std::string root = "1.2.840.10008.5.1.4.1.1.";
  if (uid.rfind(root, 0) != 0) return false;
  const std::string rest = uid.substr(root.size());
  const std::string n = rest.substr(0, rest.find('.'));
  for (const char* image : {"1", "2", "3", "4", "6", "7", "12", "20", "77", "128", "130"})
    if (n == image) return true;
  return false;
}

}  // namespace

namespace {

// Walks a dataset from `at` in the encoding of `syntax`; the problem, or "".
std::string datasetProblem(Walker& w, std::size_t at, std::size_t size, const std::string& syntax,
                           const std::string& sopClass) {
  try {
    w.dataset(at, size, syntax != "1.2.840.10008.1.2", 0);
    // An image's file must hold its pixels: a file cut between two elements parses,
    // but lacks them.
    if (w.pixelBytes_ < 0 && (w.rows_ > 0 || isImageStorage(sopClass))) return "truncated: no pixel data";
  } catch (const Problem& p) {
    return p.text;
  }
  if (w.pixelBytes_ >= 0 && !w.encapsulated_ && w.rows_ > 0 && w.columns_ > 0 && w.bitsAllocated_ > 0) {
    const std::int64_t expected = static_cast<std::int64_t>(w.rows_) * w.columns_ * std::max(1L, w.frames_) *
                                  std::max(1L, w.samples_) * w.bitsAllocated_ / 8;
    if (w.pixelBytes_ < expected)
      return "truncated pixel data: " + std::to_string(w.pixelBytes_) + " bytes for " + std::to_string(expected);
  }
  return "";
}

bool isUpper(unsigned char c) { return c >= 'A' && c <= 'Z'; }

// A dataset without preamble and file meta information (ACR-NEMA style), as GDCM also
// reads them: its first element is a group length (gggg,0000) of group 0000 or 0008, or
// an element of group 0008 (identifying information). Whether d starts like one:
bool startsLikeBareDataset(const std::vector<unsigned char>& d) {
  if (d.size() < 8) return false;
  const unsigned group = d[0] | (d[1] << 8), element = d[2] | (d[3] << 8);
  return group == 0x0008 || (group == 0x0000 && element == 0x0000);
}

// The walk of such a dataset, d the whole file.
DicomFileCheck checkBareDataset(const std::vector<unsigned char>& d) {
  DicomFileCheck out;
  out.dicom = true;
  const bool explicitVr = isUpper(d[4]) && isUpper(d[5]);
  Walker w(d, &out.values);
  out.problem = datasetProblem(w, 0, d.size(), explicitVr ? "1.2.840.10008.1.2.1" : "1.2.840.10008.1.2", "");
  if (!out.problem.empty()) out.problem = "a dataset without the DICOM preamble: " + out.problem;
  return out;
}

// The first `n` bytes of the stream (fewer in a shorter file).
std::vector<unsigned char> readStart(std::istream& in, std::size_t n) {
  std::vector<unsigned char> d(n);
  in.read(reinterpret_cast<char*>(d.data()), static_cast<std::streamsize>(n));
  d.resize(static_cast<std::size_t>(in.gcount()));
  return d;
}

// Appends the rest of the stream to d, a megabyte at a time (a pipe has no size).
void readRest(std::istream& in, std::vector<unsigned char>& d) {
  constexpr std::size_t kPiece = std::size_t{1} << 20;
  while (in) {
    const std::size_t have = d.size();
    d.resize(have + kPiece);
    in.read(reinterpret_cast<char*>(d.data() + have), static_cast<std::streamsize>(kPiece));
    d.resize(have + static_cast<std::size_t>(in.gcount()));
  }
}

}  // namespace

const std::uint32_t DicomFileCheck::kIdentity[] = {
    0x00080008u,  // ImageType
    0x00080060u,  // Modality
    0x0008103Eu,  // SeriesDescription
    0x00100020u,  // PatientID
    0x00180050u,  // SliceThickness
    0x0020000Du,  // StudyInstanceUID
    0x0020000Eu,  // SeriesInstanceUID
    0x00200013u,  // InstanceNumber
    0x00200032u,  // ImagePositionPatient
    0x00200037u,  // ImageOrientationPatient
    0x00280010u,  // Rows
    0x00280011u,  // Columns
    0x00280030u,  // PixelSpacing
};
const std::size_t DicomFileCheck::kIdentityCount = sizeof kIdentity / sizeof kIdentity[0];

DicomFileCheck checkDicomFile(const std::string& path) {
  DicomFileCheck out;
  std::ifstream in(path, std::ios::binary);
  if (!in) return out;
  // Whether a file is DICOM at all is told by its first kilobyte; only a DICOM file is
  // read whole (its walk visits every element). An image of gigabytes is not.
  constexpr std::size_t kStartBytes = 1024;
  std::vector<unsigned char> d = readStart(in, kStartBytes);
  // A file named .dcm too short for the preamble is a slice cut short, not some other
  // file: GDCM would skip it and the series would lose a slice without a word.
  std::string lower = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (d.size() < 132 && lower == ".dcm")
    return {true, "truncated: " + std::to_string(d.size()) + " bytes, too short for a DICOM file", {}};
  if (d.size() < 132 || d[128] != 'D' || d[129] != 'I' || d[130] != 'C' || d[131] != 'M') {
    // The marker elsewhere near the start: a Part 10 file with bytes inserted or lost,
    // which GDCM then parses from byte 0 (it allocated gigabytes on such a file).
    const std::string start(d.begin(), d.end());
    const std::size_t marker = start.find("DICM");
    if (marker != std::string::npos && marker != 128)
      return {true, "the DICOM marker 'DICM' is at byte " + std::to_string(marker) + ", not 128 (bytes inserted or lost)", {}};
    if (!startsLikeBareDataset(d)) return out;
    readRest(in, d);
    return checkBareDataset(d);
  }
  readRest(in, d);
  out.dicom = true;
  Walker w(d, &out.values);
  std::string syntax, sopClass;
  std::size_t at = 132;
  try {
    // File meta information: group 0002, explicit VR little endian.
    while (true) {
      w.need(at, 8, 0x00020000u);
      if (w.u16(at) != 0x0002) break;
      const std::size_t before = at;
      at = w.dataset(at, at + 1, true, 1);  // one element (the loop stops after it)
      const std::uint32_t tag = (static_cast<std::uint32_t>(w.u16(before)) << 16) | w.u16(before + 2);
      if (tag == 0x00020010u || tag == 0x00020002u) {
        std::string& text = tag == 0x00020010u ? syntax : sopClass;
        text.assign(d.begin() + static_cast<long>(before + 8), d.begin() + static_cast<long>(at));
        while (!text.empty() && (text.back() == '\0' || text.back() == ' ')) text.pop_back();
      }
    }
  } catch (const Problem& p) {
    out.problem = p.text;
    return out;
  }
  // Part 10 requires the transfer syntax; without it GDCM guesses the encoding and
  // asserts (aborting the process) on the first element it cannot parse.
  if (syntax.empty()) out.problem = "no transfer syntax (0002,0010) in the file meta information";
  else if (syntax != "1.2.840.10008.1.2.2")  // explicit big endian (retired): GDCM decides
    out.problem = datasetProblem(w, at, d.size(), syntax, sopClass);
  return out;
}

}  // namespace dsc::detail
