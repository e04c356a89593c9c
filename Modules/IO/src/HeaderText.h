// Internal: the text headers of NRRD and MetaImage files as the readers' safety checks
// read them (DetachedData.h, DataSizeCheck.h), before ITK does.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace dsc::detail {

// s without blanks, tabs, CR and LF at either end.
std::string trim(const std::string& s);

// The first MB of a file (less when it is shorter; empty when it cannot be read).
std::string readHeaderText(const std::string& path);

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
