#include "dsc/ParameterRange.h"

#include <cmath>
#include <sstream>

namespace dsc {

bool inRange(const ParameterRange& r, double v) {
  const bool above = r.excludesMinimum ? v > r.minimum : v >= r.minimum;
  const bool below = r.excludesMaximum ? v < r.maximum : v <= r.maximum;
  return above && below && (!r.integer || std::floor(v) == v);
}

std::string numberText(double v) {
  std::ostringstream os;
  os << v;
  std::string t = os.str();  // "1e+06" -> "1e6"
  const std::size_t e = t.find("e+");
  if (e != std::string::npos) {
    std::size_t digits = e + 2;
    while (digits + 1 < t.size() && t[digits] == '0') ++digits;
    t = t.substr(0, e + 1) + t.substr(digits);
  }
  return t;
}

std::string rangeText(const ParameterRange& r) {
  std::ostringstream os;
  if (r.integer) os << numberText(r.minimum) << ".." << numberText(r.maximum);
  else
    os << (r.excludesMinimum ? '(' : '[') << numberText(r.minimum) << ", " << numberText(r.maximum)
       << (r.excludesMaximum ? ')' : ']');
  if (*r.unit) os << ' ' << r.unit;
  return os.str();
}

}  // namespace dsc
