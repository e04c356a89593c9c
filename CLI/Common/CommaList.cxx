#include "CommaList.h"

#include <cmath>
#include <cstdlib>

#include "dsc/Error.h"

namespace dsc::cli {
namespace {

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    parts.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return parts;
}

void checkCount(std::size_t got, std::size_t count, const std::string& text, const std::string& option) {
  if (count != 0 && got != count) {
    throw ParameterError(option + ": expected " + std::to_string(count) + " comma-separated values, got '" + text + "'");
  }
}

}  // namespace

std::vector<std::string> splitList(const std::string& text, const std::string& option) {
  std::vector<std::string> parts = split(text);
  for (const std::string& p : parts)
    if (p.empty()) throw ParameterError(option + ": empty item in '" + text + "'");
  return parts;
}

std::vector<double> parseDoubles(const std::string& text, std::size_t count, const std::string& option) {
  std::vector<double> values;
  for (const std::string& part : split(text)) {
    char* end = nullptr;
    const double v = std::strtod(part.c_str(), &end);
    if (part.empty() || end != part.c_str() + part.size() || !std::isfinite(v)) {
      throw ParameterError(option + ": '" + part + "' is not a number (in '" + text + "')");
    }
    values.push_back(v);
  }
  checkCount(values.size(), count, text, option);
  return values;
}

std::vector<long long> parseIntegers(const std::string& text, std::size_t count, const std::string& option) {
  std::vector<long long> values;
  for (const std::string& part : split(text)) {
    char* end = nullptr;
    const long long v = std::strtoll(part.c_str(), &end, 10);
    if (part.empty() || end != part.c_str() + part.size()) {
      throw ParameterError(option + ": '" + part + "' is not an integer (in '" + text + "')");
    }
    values.push_back(v);
  }
  checkCount(values.size(), count, text, option);
  return values;
}

}  // namespace dsc::cli
