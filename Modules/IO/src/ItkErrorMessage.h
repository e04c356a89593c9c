// Internal: ITK's exception texts as one line.
#pragma once

#include <string>

namespace itk {
class ExceptionObject;
}

namespace dsc::detail {

// Newlines and runs of blanks collapsed to one space, trimmed.
std::string oneLine(const std::string& text);

// The description of an ITK exception (without file and line), as one line.
std::string describe(const itk::ExceptionObject& e);

}  // namespace dsc::detail
