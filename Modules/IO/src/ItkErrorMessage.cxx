#include "ItkErrorMessage.h"

#include <cctype>

#include <itkMacro.h>

#include "StderrCapture.h"
#include "dsc/OneLine.h"

namespace dsc::detail {

std::string oneLine(const std::string& text) { return dsc::oneLine(text); }

namespace {

// ITK's decoration ("ITK ERROR: NiftiImageIO(0x55d0...): ") names an object's address,
// which tells the user nothing: every "[ITK ERROR: ]Class(0x<hex>): " goes.
std::string withoutObjectAddresses(const std::string& text) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t open = text.find("(0x", i);
    if (open == std::string::npos) break;
    std::size_t close = open + 3;
    while (close < text.size() && std::isxdigit(static_cast<unsigned char>(text[close]))) ++close;
    std::size_t name = open;  // the class name before the parenthesis
    while (name > i && (std::isalnum(static_cast<unsigned char>(text[name - 1])) || text[name - 1] == '_' ||
                        text[name - 1] == ':'))
      --name;
    if (close + 2 > text.size() || text.compare(close, 3, "): ") != 0 || name == open) {
      out.append(text, i, open + 3 - i);
      i = open + 3;
      continue;
    }
    const std::string tag = "ITK ERROR: ";
    if (name >= i + tag.size() && text.compare(name - tag.size(), tag.size(), tag) == 0) name -= tag.size();
    out.append(text, i, name - i);
    i = close + 3;
  }
  out.append(text, i, std::string::npos);
  return out;
}

}  // namespace

std::string describe(const itk::ExceptionObject& e) {
  std::string text = oneLine(e.GetDescription());
  if (text.empty()) text = oneLine(e.what());
  text = withoutObjectAddresses(text);
  // The reader's own reason, printed to the captured stderr, is often the precise one.
  if (const StderrCapture* capture = StderrCapture::active()) {
    const std::string reason = capture->lastLine();
    if (!reason.empty() && text.find(reason) == std::string::npos) text += " (" + reason + ")";
  }
  return text;
}

}  // namespace dsc::detail
