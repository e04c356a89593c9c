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
  std::string problem;
  bool ended = false;  // by ElementDataFile, the last field: the data follow
  int number = 0;
  eachLine(text, [&](const std::string& line, std::size_t) {
    ++number;
    if (trim(line).empty()) return true;
    const std::string where = "header line " + std::to_string(number);
    if (line.size() > kMaxLine) {
      problem = where + " is longer than " + std::to_string(kMaxLine) + " characters";
      return false;
    }
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos) {
      problem = where + " is not a 'Name = Value' field";
      return false;
    }
    const std::string name = trim(line.substr(0, eq));
    const std::string value = trim(line.substr(eq + 1));
    if (name.empty() || name.size() > kMaxName)
      problem = where + " has a field name of " + std::to_string(name.size()) + " characters (1 to " +
                std::to_string(kMaxName) + ")";
    else if (value.size() > kMaxValue)
      problem = where + " has a value of " + std::to_string(value.size()) + " characters (at most " +
                std::to_string(kMaxValue) + ")";
    else if (name == "NDims" &&  // MetaIO reads that many values for every per-axis field
             (value.empty() || value.size() > 2 || value.find_first_not_of("0123456789") != std::string::npos ||
              std::stoi(value) < 1 || std::stoi(value) > 10))
      problem = where + ": NDims must be 1 to 10, not '" + value.substr(0, 40) + "'";
    ended = name == "ElementDataFile";
    return problem.empty() && !ended;
  });
  if (!problem.empty() || ended) return problem;
  return "the header has no ElementDataFile field (its last line)";
}

}  // namespace dsc::detail
