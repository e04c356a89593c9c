#include "DetachedData.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <vector>

#include "HeaderText.h"
#include "dsc/Error.h"

namespace dsc::detail {

namespace {

namespace fs = std::filesystem;

constexpr long kMaxPatternFiles = 100000;

std::vector<std::string> split(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// `name` (as the header wrote it) must be a regular file inside `dir`.
void requireInside(const std::string& header, const fs::path& dir, const std::string& name) {
  const fs::path p = fs::path(name).is_absolute() ? fs::path(name) : dir / name;
  std::error_code ec;
  const fs::path resolved = fs::weakly_canonical(p, ec);
  const fs::path base = fs::weakly_canonical(dir, ec);
  const auto mismatch = std::mismatch(base.begin(), base.end(), resolved.begin(), resolved.end());
  if (ec || mismatch.first != base.end())
    throw InputError(header + ": its data file '" + name +
                     "' lies outside the header's directory; refusing to read it (copy the data beside the header)");
  const fs::file_status st = fs::status(resolved, ec);
  if (ec || !fs::exists(st)) throw InputError(header + ": its data file '" + name + "' does not exist");
  if (!fs::is_regular_file(st))
    throw InputError(header + ": its data file '" + name + "' is not a regular file (a device, FIFO or directory)");
}

// A printf-style pattern with min max step: every name it makes.
void requirePattern(const std::string& header, const fs::path& dir, const std::vector<std::string>& w) {
  if (w.size() < 4) throw InputError(header + ": data file pattern '" + w[0] + "' needs min, max and step");
  long lo = 0, hi = 0, step = 0;
  try {
    lo = std::stol(w[1]);
    hi = std::stol(w[2]);
    step = std::stol(w[3]);
  } catch (const std::exception&) {
    throw InputError(header + ": data file pattern '" + w[0] + "' has an unreadable range");
  }
  if (step == 0 || (hi - lo) / step < 0 || (hi - lo) / step >= kMaxPatternFiles)
    throw InputError(header + ": data file pattern '" + w[0] + "' makes no files or too many");
  // Only %d-like conversions: anything else in a pattern is not a file name.
  const std::string& f = w[0];
  const auto pc = f.find('%');
  if (f.find('%', pc + 1) != std::string::npos || f.find_first_not_of("0123456789", pc + 1) == std::string::npos ||
      f[f.find_first_not_of("0123456789", pc + 1)] != 'd')
    throw InputError(header + ": data file pattern '" + f + "' is not a single %d pattern");
  for (long i = lo; step > 0 ? i <= hi : i >= hi; i += step) {
    char name[4096];
    std::snprintf(name, sizeof name, f.c_str(), static_cast<int>(i));
    requireInside(header, dir, name);
  }
}

}  // namespace

void requireSafeDetachedData(const std::string& header) {
  const std::string text = readHeaderText(header);
  if (text.empty()) return;  // the reader reports it
  const bool nrrd = text.rfind("NRRD", 0) == 0;
  const bool meta = !nrrd && (text.find("ElementDataFile") != std::string::npos) &&
                    (text.find("NDims") != std::string::npos || text.find("ObjectType") != std::string::npos);
  if (!nrrd && !meta) return;
  const fs::path dir = fs::path(header).parent_path().empty() ? fs::path(".") : fs::path(header).parent_path();

  const std::vector<HeaderField> fields = nrrd ? nrrdFields(text) : metaImageFields(text);
  const HeaderField* data = nrrd ? findField(fields, "data file") : findField(fields, "ElementDataFile");
  if (nrrd && !data) data = findField(fields, "datafile");
  if (!data) return;
  const std::string& value = data->value;
  if (meta && (value == "LOCAL" || value == "Local" || value == "local")) return;
  const std::vector<std::string> w = split(value);
  if (w.empty()) throw InputError(header + ": an empty data file name");
  if (w[0] == "LIST") {  // the names follow, one per line, to the end of the file
    std::istringstream rest(text.substr(std::min(text.size(), data->lineEnd)));
    for (std::string name; std::getline(rest, name);) {
      name = trim(name);
      if (!name.empty()) requireInside(header, dir, name);
    }
    return;
  }
  if (w[0].find('%') != std::string::npos) {
    requirePattern(header, dir, w);
    return;
  }
  requireInside(header, dir, value);
}

}  // namespace dsc::detail
