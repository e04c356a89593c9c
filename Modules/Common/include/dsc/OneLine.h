// Error messages are one line: runs of white space (newlines included, as ITK's
// multi-line exception texts have them) become one space, ends trimmed.
#pragma once

#include <cctype>
#include <string>

namespace dsc {

inline std::string oneLine(const std::string& text) {
  std::string out;
  bool blank = false;
  for (const char c : text) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      blank = !out.empty();
      continue;
    }
    if (blank) out += ' ';
    blank = false;
    out += c;
  }
  return out;
}

}  // namespace dsc
