// A parameter's allowed range, written once beside its default and read by every
// front end: the library's checks, the command line's parser and --help, the 3D Slicer
// description, the ITK filter and Python.
#pragma once

#include <string>

namespace dsc {

struct ParameterRange {
  const char* name;  // as the messages name it
  double minimum;
  double maximum;
  bool integer;
  const char* unit;  // "" for none
  bool excludesMinimum = false;  // (minimum, ...: the bound itself is refused
  bool excludesMaximum = false;  // ..., maximum)
};

// Whether v lies in the range (and is whole for an integer parameter); NaN never.
bool inRange(const ParameterRange& r, double v);

// A bound as messages and help print it: "0.1", "1000", "1e6".
std::string numberText(double v);

// "2..255" for an integer range, "[0, 1e9] MB" or "(0, 10]" for a real one.
std::string rangeText(const ParameterRange& r);

}  // namespace dsc
