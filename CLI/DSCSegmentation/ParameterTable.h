// The one description of DSCSegmentation's parameters. The TCLAP parser
// (SegmentationOptions.cxx) builds its arguments from this table and `--xml` prints the
// 3D Slicer (SlicerExecutionModel) module description generated from it, so the human
// command line and the one Slicer builds cannot drift apart.
//
// Flags: the human form uses hyphens (--max-iterations); Slicer's parser accepts only
// letters, digits and '_' in a <longflag>, so the XML names the same option with
// underscores (--max_iterations) and the parser maps '_' to '-' in long option names
// (normaliseLongFlags).
#pragma once

#include <string>
#include <vector>

namespace dsc::cli {

// The SlicerExecutionModel tag of a parameter (also its TCLAP argument type).
enum class ParamKind {
  Integer,            // TCLAP::ValueArg<int>
  Double,             // TCLAP::ValueArg<double>
  Boolean,            // TCLAP::SwitchArg (Slicer passes a bare flag when true)
  String,             // TCLAP::ValueArg<std::string>
  StringVector,       // comma-joined strings
  DoubleVector,       // comma-joined numbers
  StringEnumeration,  // one of `elements`
  Image,              // a volume file; `type` scalar or label
  Geometry,           // a mesh file; `type` model
  File,               // any file
};

struct ParameterGroup {
  std::string key;          // referenced by ParameterSpec::group
  std::string label;
  std::string description;
  bool advanced = false;    // <parameters advanced="true">
};

struct ParameterSpec {
  std::string group;        // ParameterGroup::key; empty: command line only, not in the XML
  ParamKind kind = ParamKind::String;
  std::string name;         // XML <name>: a C identifier
  std::string flag;         // long option without "--" (hyphens); empty for a positional
  int index = -1;           // positional (Slicer <index>); -1 for a flagged option
  std::string label;        // GUI label
  std::string description;  // GUI tooltip and --help text
  std::string defaultValue; // as the XML writes it ("" = none); the parser's default too
  std::string valueHint;    // --help placeholder ("N", "OUT.nrrd")
  std::string channel;      // input/output for Image, Geometry, File
  std::string type;         // Image: scalar|label; Geometry: model
  std::string fileExtensions;  // e.g. ".vtu"
  std::string reference;    // Image: the parameter whose geometry it shares
  bool required = false;    // positional that the human command line needs
  bool hasConstraints = false;
  std::string minimum, maximum, step;  // <constraints> (GUI range; the parser checks its own)
  std::vector<std::string> elements;   // StringEnumeration
};

// A Slicer return parameter: channel output, no flag, no index; written to
// --returnparameterfile as "name = value".
struct ReturnParameterSpec {
  ParamKind kind = ParamKind::Double;  // Integer, Double or DoubleVector
  std::string name, label, description;
};

// How many --probability-k slots the table has (Slicer's map inputs).
inline constexpr int kProbabilitySlots = 6;

const std::vector<ParameterGroup>& parameterGroups();
const std::vector<ParameterSpec>& parameterTable();
const std::vector<ReturnParameterSpec>& returnParameterTable();

// The table entry with this long flag (hyphen form), or nullptr.
const ParameterSpec* findParameter(const std::string& flag);

// The XML <longflag> of a flag: hyphens become underscores.
std::string slicerLongFlag(const std::string& flag);

// argv with every "--a_b" that names a table option rewritten to "--a-b", and
// "--a-b=v" split into "--a-b" "v" (TCLAP takes a value after a space only); anything
// else is left as it was (an unknown option keeps the spelling the user typed).
std::vector<std::string> normaliseLongFlags(int argc, const char* const* argv);

// The SlicerExecutionModel XML document (starts with "<?xml").
std::string moduleDescriptionXml();

}  // namespace dsc::cli
