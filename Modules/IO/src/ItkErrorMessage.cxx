#include "ItkErrorMessage.h"

#include <cctype>

#include <itkMacro.h>

#include "dsc/OneLine.h"

namespace dsc::detail {

std::string oneLine(const std::string& text) { return dsc::oneLine(text); }

std::string describe(const itk::ExceptionObject& e) {
  std::string text = oneLine(e.GetDescription());
  if (text.empty()) text = oneLine(e.what());
  return text;
}

}  // namespace dsc::detail
