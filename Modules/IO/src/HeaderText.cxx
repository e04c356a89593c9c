#include "HeaderText.h"

#include <fstream>

namespace dsc::detail {

namespace {

constexpr std::size_t kHeaderBytes = 1 << 20;

}  // namespace

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

std::string readHeaderText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::string text(kHeaderBytes, '\0');
  in.read(&text[0], static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

std::vector<HeaderField> nrrdFields(const std::string& text) {
  std::vector<HeaderField> fields;
  eachLine(text, [&](const std::string& line, std::size_t end) {
    if (line.empty()) return false;  // the end of a NRRD header
    const auto colon = line.find(':');
    if (line[0] != '#' && colon != std::string::npos)
      fields.push_back({trim(line.substr(0, colon)), trim(line.substr(colon + 1)), end});
    return true;
  });
  return fields;
}

std::vector<HeaderField> metaImageFields(const std::string& text) {
  std::vector<HeaderField> fields;
  eachLine(text, [&](const std::string& line, std::size_t end) {
    const auto eq = line.find('=');
    if (eq == std::string::npos) return true;
    fields.push_back({trim(line.substr(0, eq)), trim(line.substr(eq + 1)), end});
    return fields.back().key != "ElementDataFile";  // the last header line
  });
  return fields;
}

const HeaderField* findField(const std::vector<HeaderField>& fields, const std::string& key) {
  for (const HeaderField& f : fields)
    if (f.key == key) return &f;
  return nullptr;
}

}  // namespace dsc::detail
