// Locale-free number output. std::to_chars gives the shortest text that reads back to
// the same double, so ASCII exports lose nothing and stay compact.
#pragma once

#include <charconv>
#include <ostream>

namespace dsc::detail {

struct Shortest {
  double value;
};

inline std::ostream& operator<<(std::ostream& out, Shortest s) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, s.value);
  return out.write(buffer, r.ptr - buffer);
}

// At most `width` characters: the shortest round-trip text if it fits, otherwise as
// many significant digits as fit (CalculiX rejects numeric fields over 20 characters).
struct Bounded {
  double value;
  int width;
};

inline std::ostream& operator<<(std::ostream& out, Bounded b) {
  char buffer[40];
  auto r = std::to_chars(buffer, buffer + sizeof buffer, b.value);
  for (int digits = 16; r.ptr - buffer > b.width && digits > 1; --digits) {
    r = std::to_chars(buffer, buffer + sizeof buffer, b.value, std::chars_format::general, digits);
  }
  return out.write(buffer, r.ptr - buffer);
}

}  // namespace dsc::detail
