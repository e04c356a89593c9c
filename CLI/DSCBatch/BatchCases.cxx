#include "BatchCases.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <system_error>

#include "dsc/Error.h"
#include "dsc/io/ImageReader.h"
#include "dsc/segmentation/RunEstimate.h"

namespace dsc::batch {
namespace {

namespace fs = std::filesystem;

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

fs::path canonicalOrAbsolute(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(p, ec);
  return ec ? fs::absolute(p) : c;
}

bool inside(const fs::path& child, const fs::path& parent) {
  const fs::path c = canonicalOrAbsolute(child), p = canonicalOrAbsolute(parent);
  auto ci = c.begin();
  for (auto pi = p.begin(); pi != p.end(); ++pi, ++ci)
    if (ci == c.end() || *ci != *pi) return false;
  return true;
}

void addSeries(const std::string& root, const fs::path& out, const DicomInventoryParameters& p,
               std::vector<BatchCase>& cases) {
  if (inside(out, root))
    throw InputError(out.string() + ": the output folder lies inside the input folder " + root +
                     "; write the outputs elsewhere");
  for (DicomSeriesRecord& s : inventoryDicomTree(root, p)) {
    BatchCase c;
    c.dicom = true;
    c.segment = s.segment;
    c.reason = s.reason;
    c.outputDir = (out / safeName(s.patientId, "unknown-patient") / safeName(s.studyUid, "unknown-study") /
                   safeName(s.seriesUid, "unknown-series"))
                      .string();
    c.series = std::move(s);
    cases.push_back(std::move(c));
  }
}

}  // namespace

std::string BatchCase::sizeText() const {
  if (!dicom) {
    if (!header) return "";
    const auto& n = header->size;
    return std::to_string(n[0]) + "x" + std::to_string(n[1]) + "x" + std::to_string(n[2]);
  }
  return std::to_string(series.columns) + "x" + std::to_string(series.rows) + "x" + std::to_string(series.files.size());
}

std::string BatchCase::spacingText() const {
  std::ostringstream s;
  if (!dicom) {
    if (!header) return "";
    s << header->spacing[0] << "x" << header->spacing[1] << "x" << header->spacing[2];
    return s.str();
  }
  if (series.pixelSpacing[0] <= 0.0) return "";
  s << series.pixelSpacing[1] << "x" << series.pixelSpacing[0] << "x" << series.sliceGap;
  return s.str();
}

std::string safeName(const std::string& text, const std::string& fallback) {
  std::string out;
  for (unsigned char c : text) {
    const bool keep = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' ||
                      c == '-' || c == '_';
    out.push_back(keep ? static_cast<char>(c) : '_');
    if (out.size() == 64) break;
  }
  if (out.empty() || out == "." || out == "..") return fallback;
  return out;
}

namespace {

// The file name without a volume format's extension, or "" for any other file.
std::string volumeStem(const fs::path& file) {
  const std::string name = file.filename().string();
  for (const char* e : {".nii.gz", ".nrrd", ".nhdr", ".nii", ".mha", ".mhd", ".tif", ".tiff"}) {
    const std::string ext = e;
    if (name.size() > ext.size() && name.compare(name.size() - ext.size(), std::string::npos, ext) == 0)
      return name.substr(0, name.size() - ext.size());
  }
  return "";
}

// One volume file as a case, its folder named for the file (made unique by `stems`).
void addVolume(const fs::path& file, const fs::path& out, std::map<std::string, int>& stems,
               std::vector<BatchCase>& cases) {
  BatchCase c;
  c.volume = file.string();
  const std::string stem = volumeStem(file);
  std::string name = safeName(stem.empty() ? file.filename().string() : stem, "volume");
  if (const int n = stems[name]++; n > 0) name += "-" + std::to_string(n + 1);
  c.outputDir = (out / "volumes" / name).string();
  cases.push_back(std::move(c));
}

}  // namespace

std::vector<BatchCase> collectCases(const std::string& input, const std::string& outputDir,
                                    const DicomInventoryParameters& p) {
  std::error_code ec;
  const fs::path out(outputDir);
  std::vector<BatchCase> cases;
  if (fs::is_directory(input, ec)) {
    addSeries(input, out, p, cases);
    return cases;
  }
  if (!fs::is_regular_file(input, ec)) throw InputError(input + ": no such file or directory");
  std::map<std::string, int> stems;
  if (!volumeStem(input).empty()) {  // one volume: a batch of one case
    addVolume(input, out, stems, cases);
    return cases;
  }
  std::ifstream list(input);
  if (!list) throw InputError(input + ": cannot be read");
  const fs::path base = fs::path(input).parent_path();
  std::string line;
  for (int number = 1; std::getline(list, line); ++number) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    if (const auto comma = line.find(','); comma != std::string::npos) line.erase(comma);
    line = trimmed(line);
    if (line.size() >= 2 && line.front() == '"' && line.back() == '"') line = line.substr(1, line.size() - 2);
    if (line.empty()) continue;
    fs::path entry(line);
    if (entry.is_relative()) entry = base / entry;
    const std::string where = input + ":" + std::to_string(number);
    if (fs::is_directory(entry, ec)) {
      addSeries(entry.string(), out, p, cases);
    } else if (fs::is_regular_file(entry, ec)) {
      addVolume(entry, out, stems, cases);
    } else {
      throw InputError(where + ": " + entry.string() + ": no such file or directory");
    }
  }
  return cases;
}

namespace {

// The spacing as far as it is known: a missing (not positive) value takes the largest
// known one, which errs towards a larger estimate; nothing when none is known.
std::optional<std::array<double, 3>> knownSpacing(std::array<double, 3> s) {
  const double largest = std::max({s[0], s[1], s[2]});
  if (!(largest > 0.0)) return std::nullopt;
  for (double& v : s)
    if (!(v > 0.0)) v = largest;
  return s;
}

}  // namespace

void estimateCases(std::vector<BatchCase>& cases, const CaseEstimateOptions& o) {
  for (BatchCase& c : cases) {
    std::uint64_t voxels = 0;
    std::optional<std::array<double, 3>> spacing;  // mm
    if (c.dicom) {
      const DicomSeriesRecord& s = c.series;
      voxels = static_cast<std::uint64_t>(std::max(0, s.rows)) * static_cast<std::uint64_t>(std::max(0, s.columns)) *
               s.files.size();
      spacing = knownSpacing({s.pixelSpacing[0], s.pixelSpacing[1], s.sliceGap});
    } else {
      std::error_code ec;
      voxels = static_cast<std::uint64_t>(fs::file_size(c.volume, ec)) / 2;
      try {
        ReadOptions header;
        header.headerOnly = true;
        header.spacing = o.spacing;
        const ImageGeometry g = readImage(c.volume, header).volume.geometry;
        c.header = g;
        voxels = g.voxelCount();
        spacing = g.spacing;
      } catch (const std::exception&) {
        // the case's own read reports what is wrong with the file
      }
    }
    if (o.spacing) spacing = o.spacing;
    RunEstimateParameters p = o.run;
    if (o.edgeLengthMm > 0.0 && spacing) p.edgeVoxels = edgeInVoxelLengths(o.edgeLengthMm, *spacing);
    const RunEstimate e = estimateRun(voxels, p);
    c.estimateMB = e.peakMB;
    c.estimateMinutes = static_cast<std::uint64_t>(e.seconds / 60.0) + 1;
  }
}

}  // namespace dsc::batch
