// Internal: the text headers of NRRD and MetaImage files as the readers' safety checks
// read them (DetachedData.h, DataSizeCheck.h), before ITK does.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace dsc::detail {

// s without blanks, tabs, CR and LF at either end.
std::string trim(const std::string& s);

// Whether s ends with suffix (file names: which reader or writer a path asks for).
inline bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The first MB of a file (less when it is shorter; empty when it cannot be read).
std::string readHeaderText(const std::string& path);

// The text's lines (without their CR LF or LF; the last also without one) with the
// offset just after each, calling take(line, end) until it returns false.
template <class Take>
void eachLine(const std::string& text, Take&& take) {
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t eol = text.find('\n', at);
    std::string line = text.substr(at, eol == std::string::npos ? std::string::npos : eol - at);
    at = eol == std::string::npos ? text.size() : eol + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!take(line, at)) return;
  }
}

struct HeaderField {
  std::string key, value;  // trimmed
  std::size_t lineEnd = 0; // offset in the text just after the field's line
};

// NRRD: "key: value" lines (comments skipped) up to the blank line that ends the header.
std::vector<HeaderField> nrrdFields(const std::string& text);
// MetaImage: "Key = Value" lines up to ElementDataFile, always the last one.
std::vector<HeaderField> metaImageFields(const std::string& text);

// The first field named `key`, or null.
const HeaderField* findField(const std::vector<HeaderField>& fields, const std::string& key);

}  // namespace dsc::detail
