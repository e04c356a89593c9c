#include "MetaImageHeaderCheck.h"

#include <cctype>

#include "HeaderText.h"

namespace dsc::detail {

namespace {

bool endsWithNoCase(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  for (std::size_t i = 0; i < suffix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) != suffix[i]) return false;
  return true;
}

}  // namespace

std::string metaImageHeaderProblem(const std::string& path) {
  if (!endsWithNoCase(path, ".mha") && !endsWithNoCase(path, ".mhd")) return "";
  const std::string text = readHeaderText(path);
  if (text.empty()) return "";  // empty or unreadable: the reader says so
  // MetaIO copies names and string values into buffers of 255 characters.
  constexpr std::size_t kMaxLine = 1000, kMaxName = 200, kMaxValue = 250;
  std::size_t at = 0;
  for (int number = 1; at < text.size(); ++number) {
    std::size_t eol = text.find('\n', at);
    if (eol == std::string::npos) eol = text.size();
    std::string line = text.substr(at, eol - at);
    at = eol + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty()) continue;
    const std::string where = "header line " + std::to_string(number);
    if (line.size() > kMaxLine) return where + " is longer than " + std::to_string(kMaxLine) + " characters";
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos) return where + " is not a 'Name = Value' field";
    const std::string name = trim(line.substr(0, eq));
    if (name.empty() || name.size() > kMaxName)
      return where + " has a field name of " + std::to_string(name.size()) + " characters (1 to " +
             std::to_string(kMaxName) + ")";
    const std::string value = trim(line.substr(eq + 1));
    if (value.size() > kMaxValue)
      return where + " has a value of " + std::to_string(value.size()) + " characters (at most " +
             std::to_string(kMaxValue) + ")";
    if (name == "NDims") {  // MetaIO reads that many values for every per-axis field
      if (value.empty() || value.size() > 2 || value.find_first_not_of("0123456789") != std::string::npos ||
          std::stoi(value) < 1 || std::stoi(value) > 10)
        return where + ": NDims must be 1 to 10, not '" + value.substr(0, 40) + "'";
    }
    if (name == "ElementDataFile") return "";  // the last field: the data follow
  }
  return "the header has no ElementDataFile field (its last line)";
}

}  // namespace dsc::detail
