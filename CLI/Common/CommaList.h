// Parsing of comma-separated option values such as "0.5,99.5" or "1,1,2.5".
#pragma once

#include <string>
#include <vector>

namespace dsc::cli {

// Exactly `count` finite numbers separated by commas (count = 0: any number >= 1).
// Throws ParameterError("<option>: ...") otherwise.
std::vector<double> parseDoubles(const std::string& text, std::size_t count, const std::string& option);

// Non-empty comma-separated items (file names, phase names). Throws ParameterError for
// an empty item.
std::vector<std::string> splitList(const std::string& text, const std::string& option);

// The same for integers.
std::vector<long long> parseIntegers(const std::string& text, std::size_t count, const std::string& option);

}  // namespace dsc::cli
