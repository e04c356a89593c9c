#include "NiftiHeaderCheck.h"

#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

#include "HeaderText.h"

namespace dsc::detail {

namespace {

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
  std::int32_t i32(std::size_t at) const {
    unsigned char v[4] = {b_[at], b_[at + 1], b_[at + 2], b_[at + 3]};
    if (swap_) {
      std::swap(v[0], v[3]);
      std::swap(v[1], v[2]);
    }
    std::int32_t x;
    std::memcpy(&x, v, 4);
    return x;
  }
  double f64(std::size_t at) const {
    unsigned char v[8];
    std::memcpy(v, b_ + at, 8);
    if (swap_)
      for (int i = 0; i < 4; ++i) std::swap(v[i], v[7 - i]);
    double x;
    std::memcpy(&x, v, 8);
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

// "" when v is zero or a normal number (of the header's precision) within `limit`.
template <typename Real>
std::string valueProblem(Real v, double limit, const std::string& field) {
  std::ostringstream os;
  if (!std::isfinite(v)) os << field << " is not finite";
  else if (v != Real(0) && std::fpclassify(v) != FP_NORMAL) os << field << " holds a denormal number (" << v << ")";
  else if (std::abs(v) > limit) os << field << " holds " << v << ", beyond " << (limit >= 1e6 ? limit == 1e6 ? "1e6" : "1e9" : "1");
  return os.str();
}


// The offsets of the fields checked, in the NIfTI-1 (348-byte) and NIfTI-2 (540-byte)
// layouts.
struct Layout {
  std::size_t pixdim, qformCode, sformCode, quatern, srow;
  bool wide;  // 8-byte reals, 4-byte codes
};
constexpr Layout kNifti1{76, 252, 254, 256, 280, false};
constexpr Layout kNifti2{104, 344, 348, 352, 400, true};

}  // namespace

std::string niftiHeaderProblem(const std::string& path) {
  if (!endsWith(path, ".nii") && !endsWith(path, ".nii.gz") && !endsWith(path, ".hdr")) return "";
  constexpr int kHeaderBytes = 540;
  unsigned char bytes[kHeaderBytes] = {};
  gzFile f = gzopen(path.c_str(), "rb");  // reads plain files as they are
  if (!f) return "";
  const int got = gzread(f, bytes, kHeaderBytes);
  gzclose(f);
  if (got < 348) return "";  // too short: the reader reports it
  // The header's size gives its version and byte order (niftilib reads others by guesswork,
  // and then allocates what their fields say).
  const Header native(bytes, false), swapped(bytes, true);
  const Layout* layout = nullptr;
  bool swap = false;
  for (const Header* h : {&native, &swapped}) {
    if (h->i32(0) == 348) layout = &kNifti1;
    else if (h->i32(0) == 540 && got >= 540) layout = &kNifti2;
    if (layout) {
      swap = h == &swapped;
      break;
    }
  }
  if (!layout)
    return "not a NIfTI or ANALYZE header (its size field is " + std::to_string(native.i32(0)) + ", not 348 or 540)";
  const Header h(bytes, swap);
  const auto real = [&](std::size_t index, std::size_t base) {
    return layout->wide ? h.f64(base + 8 * index) : static_cast<double>(h.f32(base + 4 * index));
  };
  const auto problem = [&](double v, double limit, const std::string& field) {
    return layout->wide ? valueProblem(v, limit, field) : valueProblem(static_cast<float>(v), limit, field);
  };
  for (std::size_t a = 1; a <= 3; ++a)
    if (auto p = problem(real(a, layout->pixdim), 1e6, "the voxel size (pixdim[" + std::to_string(a) + "])"); !p.empty())
      return p;
  const long qformCode = layout->wide ? h.i32(layout->qformCode) : h.i16(layout->qformCode);
  const long sformCode = layout->wide ? h.i32(layout->sformCode) : h.i16(layout->sformCode);
  if (qformCode > 0) {
    static const char* const kFields[] = {"quatern_b", "quatern_c", "quatern_d", "qoffset_x", "qoffset_y", "qoffset_z"};
    for (std::size_t i = 0; i < 6; ++i)
      if (auto p = problem(real(i, layout->quatern), i < 3 ? 1.0 + 1e-6 : 1e9, std::string("the qform (") + kFields[i] + ")");
          !p.empty())
        return p;
  }
  if (sformCode > 0) {
    static const char* const kAxes[] = {"x", "y", "z"};
    for (std::size_t r = 0; r < 3; ++r)
      for (std::size_t c = 0; c < 4; ++c)
        if (auto p = problem(real(4 * r + c, layout->srow), 1e9,
                             std::string("the sform (srow_") + kAxes[r] + "[" + std::to_string(c) + "])");
            !p.empty())
          return p;
  }
  return "";
}

}  // namespace dsc::detail
