// The CLIs' error output: one line, "<program>: error: <message>".
#pragma once

#include <functional>
#include <string>

namespace dsc::cli {

// Newlines and runs of blanks collapsed to single spaces (ITK messages span lines).
std::string oneLine(const std::string& text);

// The message for a command-line parse error (TCLAP's error text and argument id), in
// the user's terms: "unknown option --frobnicate (see --help)" rather than TCLAP's
// "Couldn't find match for argument (Argument: --frobnicate)".
std::string commandLineError(const std::string& error, const std::string& argId);

// Prints "<program>: error: <message>" (made one line) to stderr.
void reportError(const std::string& program, const std::string& message);

// Runs body() and turns every escaping exception into one error line: returns body's
// result, or 1 after an error (2 for a ParameterError, i.e. a usage problem). ITK's
// exceptions derive from std::exception and are caught here too.
int runGuarded(const std::string& program, const std::function<int()>& body);

}  // namespace dsc::cli
