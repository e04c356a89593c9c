#include "NrrdHeaderCheck.h"

#include <algorithm>
#include <fstream>
#include <iterator>

#include "HeaderText.h"

namespace dsc::detail {

namespace {

// The field identifiers of the NRRD format (teem's nrrdField table, with the spellings
// without blanks that it also takes).
bool isNrrdField(const std::string& key) {
  static const char* const kFields[] = {
      "dimension", "type", "encoding", "endian", "content", "min", "max", "oldmin", "old min", "oldmax",
      "old max", "sizes", "spacings", "thicknesses", "axis mins", "axismins", "axis maxs", "axismaxs",
      "centers", "centerings", "labels", "units", "kinds", "space", "space dimension", "space units",
      "space origin", "space directions", "measurement frame", "sample units", "sampleunits", "line skip",
      "lineskip", "byte skip", "byteskip", "data file", "datafile", "number", "block size", "blocksize"};
  return std::find(std::begin(kFields), std::end(kFields), key) != std::end(kFields);
}

}  // namespace

std::string nrrdHeaderProblem(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  if (in.gcount() < 4 || std::string(magic, 4) != "NRRD") return "";
  const std::string text = readHeaderText(path);
  constexpr std::size_t kMaxLine = 1000;
  bool dataFileList = false;  // after "data file: LIST" every line names a file
  std::string problem;
  int number = 0;
  // The last line may lack its newline (a file cut short): NrrdIO reads it all the same.
  eachLine(text, [&](const std::string& line, std::size_t) {
    ++number;
    if (line.empty()) return false;  // the blank line ends the header
    if (number == 1 || line[0] == '#') return true;
    const std::string where = "header line " + std::to_string(number);
    if (line.size() > kMaxLine) {
      problem = where + " is longer than " + std::to_string(kMaxLine) + " characters";
      return false;
    }
    if (dataFileList || line.find(":=") != std::string::npos) return true;  // a file name, a key/value pair
    const std::size_t colon = line.find(": ");
    const std::string key = colon == std::string::npos ? std::string() : line.substr(0, colon);
    if (!isNrrdField(key)) {
      problem = where + " is not a NRRD field (a missing blank line before the data?)";
      return false;
    }
    if (key == "data file" || key == "datafile") dataFileList = trim(line.substr(colon + 2)).rfind("LIST", 0) == 0;
    return true;
  });
  return problem;
}

}  // namespace dsc::detail
