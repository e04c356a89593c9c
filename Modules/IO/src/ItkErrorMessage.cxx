#include "ItkErrorMessage.h"

#include <cctype>

#include <itkMacro.h>

namespace dsc::detail {

std::string oneLine(const std::string& text) {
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

std::string describe(const itk::ExceptionObject& e) {
  std::string text = oneLine(e.GetDescription());
  if (text.empty()) text = oneLine(e.what());
  return text;
}

}  // namespace dsc::detail
