#include "ErrorReporting.h"

#include <cctype>
#include <exception>
#include <iostream>

#include "dsc/Error.h"
#include "dsc/OneLine.h"

namespace dsc::cli {

std::string oneLine(const std::string& text) { return dsc::oneLine(text); }

std::string commandLineError(const std::string& error, const std::string& argId) {
  std::string arg = argId;
  for (const char* tag : {"Argument: ", "Arguments: "})
    if (arg.rfind(tag, 0) == 0) arg = arg.substr(std::string(tag).size());
  if (error.rfind("Couldn't find match for argument", 0) == 0)
    return (arg.rfind("-", 0) == 0 ? "unknown option " : "unexpected argument ") + arg + " (see --help)";
  const std::string missing = "Required argument missing: ";
  if (error.rfind(missing, 0) == 0) return "missing " + error.substr(missing.size()) + " (see --help)";
  return arg.empty() || arg == " " ? error : error + " (" + arg + ")";
}

void reportError(const std::string& program, const std::string& message) {
  std::cout.flush();
  std::cerr << program << ": error: " << oneLine(message) << std::endl;
}

int runGuarded(const std::string& program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const ParameterError& e) {
    reportError(program, e.what());
    return 2;
  } catch (const InternalError& e) {
    reportError(program, std::string("internal error (a bug, please report it): ") + e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    reportError(program, "out of memory");
    return 1;
  } catch (const std::exception& e) {
    reportError(program, e.what());
    return 1;
  } catch (...) {
    reportError(program, "unexpected error");
    return 1;
  }
}

}  // namespace dsc::cli
