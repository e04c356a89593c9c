#include "ItkErrorMessage.h"

#include <regex>

#include <itkMacro.h>

#include "StderrCapture.h"
#include "dsc/OneLine.h"

namespace dsc::detail {

std::string oneLine(const std::string& text) { return dsc::oneLine(text); }

std::string describe(const itk::ExceptionObject& e) {
  std::string text = oneLine(e.GetDescription());
  if (text.empty()) text = oneLine(e.what());
  // ITK's decoration ("ITK ERROR: NiftiImageIO(0x55d0...): ") names an object's address,
  // which tells the user nothing.
  static const std::regex decoration(R"((ITK ERROR: )?[A-Za-z_:]+ ?\(0x[0-9a-fA-F]+\): )");
  text = std::regex_replace(text, decoration, "");
  // The reader's own reason, printed to the captured stderr, is often the precise one.
  if (const StderrCapture* capture = StderrCapture::active()) {
    const std::string reason = capture->lastLine();
    if (!reason.empty() && text.find(reason) == std::string::npos) text += " (" + reason + ")";
  }
  return text;
}

}  // namespace dsc::detail
