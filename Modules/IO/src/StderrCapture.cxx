#include "StderrCapture.h"

#include <sys/mman.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <string>

namespace dsc::detail {

namespace {
thread_local const StderrCapture* activeCapture = nullptr;
}

const StderrCapture* StderrCapture::active() { return activeCapture; }

StderrCapture::StderrCapture() {
  if (activeCapture) return;  // nested: the outer one captures already
  std::fflush(stderr);
  std::cerr.flush();
  capture_ = ::memfd_create("dscseg-stderr", MFD_CLOEXEC);  // memory only, no file left
  if (capture_ < 0) return;  // then the chatter stays visible, nothing worse
  saved_ = ::dup(2);
  if (saved_ < 0 || ::dup2(capture_, 2) < 0) {
    if (saved_ >= 0) ::close(saved_);
    ::close(capture_);
    saved_ = capture_ = -1;
    return;
  }
  activeCapture = this;
}

StderrCapture::~StderrCapture() {
  if (saved_ < 0) return;
  activeCapture = nullptr;
  std::fflush(stderr);
  std::cerr.flush();
  ::dup2(saved_, 2);
  ::close(saved_);
  ::close(capture_);
}

std::string StderrCapture::lastLine() const {
  if (capture_ < 0) return "";
  std::fflush(stderr);
  std::cerr.flush();
  const off_t size = ::lseek(capture_, 0, SEEK_END);
  if (size <= 0) return "";
  const off_t from = size > 4096 ? size - 4096 : 0;
  std::string text(static_cast<std::size_t>(size - from), '\0');
  if (::pread(capture_, text.data(), text.size(), from) != static_cast<ssize_t>(text.size())) return "";
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) text.pop_back();
  std::string line = text.substr(text.find_last_of('\n') == std::string::npos ? 0 : text.find_last_of('\n') + 1);
  for (const char* tag : {"** ERROR: ", "** ERROR ", "ERROR: ", "Warning: "})
    if (line.rfind(tag, 0) == 0) line = line.substr(std::string(tag).size());
  std::string clean;
  for (const char c : line) clean.push_back(c >= 32 && c < 127 ? c : '?');  // a file may print anything
  return clean.size() > 200 ? clean.substr(0, 200) : clean;
}

}  // namespace dsc::detail
