#include "NiftiHeaderCheck.h"

#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

namespace dsc::detail {

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

class Header {
 public:
  Header(const unsigned char* bytes, bool swap) : b_(bytes), swap_(swap) {}
  std::int16_t i16(std::size_t at) const {
    unsigned char v[2] = {b_[at], b_[at + 1]};
    if (swap_) std::swap(v[0], v[1]);
    std::int16_t x;
    std::memcpy(&x, v, 2);
    return x;
  }
  float f32(std::size_t at) const {
    unsigned char v[4] = {b_[at], b_[at + 1], b_[at + 2], b_[at + 3]};
    if (swap_) {
      std::swap(v[0], v[3]);
      std::swap(v[1], v[2]);
    }
    float x;
    std::memcpy(&x, v, 4);
    return x;
  }

 private:
  const unsigned char* b_;
  bool swap_;
};

// "" when v is zero or a normal number within `limit`.
std::string valueProblem(float v, double limit, const std::string& field) {
  std::ostringstream os;
  if (!std::isfinite(v)) os << field << " is not finite";
  else if (v != 0.0f && std::fpclassify(v) != FP_NORMAL) os << field << " holds a denormal number (" << v << ")";
  else if (std::abs(v) > limit) os << field << " holds " << v << ", beyond " << (limit >= 1e6 ? limit == 1e6 ? "1e6" : "1e9" : "1");
  return os.str();
}

}  // namespace

std::string niftiHeaderProblem(const std::string& path) {
  if (!endsWith(path, ".nii") && !endsWith(path, ".nii.gz") && !endsWith(path, ".hdr")) return "";
  constexpr int kHeaderBytes = 348;
  unsigned char bytes[kHeaderBytes];
  gzFile f = gzopen(path.c_str(), "rb");  // reads plain files as they are
  if (!f) return "";
  const int got = gzread(f, bytes, kHeaderBytes);
  gzclose(f);
  if (got < kHeaderBytes) return "";  // too short: the reader reports it
  // niftilib's test for the byte order: dim[0] in 1..7 as stored, or byte-swapped.
  bool swap = false;
  {
    const Header native(bytes, false);
    if (native.i16(40) < 1 || native.i16(40) > 7) swap = true;
  }
  const Header h(bytes, swap);
  if (h.i16(40) < 1 || h.i16(40) > 7) return "";  // not a NIfTI-1 layout: the reader decides
  static const char* const kAxes[] = {"x", "y", "z"};
  for (int a = 1; a <= 3; ++a)
    if (auto p = valueProblem(h.f32(76 + 4 * a), 1e6, "the voxel size (pixdim[" + std::to_string(a) + "])"); !p.empty())
      return p;
  if (h.i16(252) > 0) {  // qform_code
    static const char* const kFields[] = {"quatern_b", "quatern_c", "quatern_d", "qoffset_x", "qoffset_y", "qoffset_z"};
    for (int i = 0; i < 6; ++i)
      if (auto p = valueProblem(h.f32(256 + 4 * i), i < 3 ? 1.0 + 1e-6 : 1e9, std::string("the qform (") + kFields[i] + ")");
          !p.empty())
        return p;
  }
  if (h.i16(254) > 0) {  // sform_code
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c)
        if (auto p = valueProblem(h.f32(280 + 16 * r + 4 * c), 1e9,
                                  std::string("the sform (srow_") + kAxes[r] + "[" + std::to_string(c) + "])");
            !p.empty())
          return p;
  }
  return "";
}

}  // namespace dsc::detail
