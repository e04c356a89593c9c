#include "BatchSummary.h"

#include <filesystem>
#include <sstream>
#include <system_error>

#include "dsc/StagedFile.h"

namespace dsc::batch {
namespace {

namespace fs = std::filesystem;

std::string csv(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' || c == '\r' ? ' ' : c);
  return out + "\"";
}

std::string json(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string patient(const BatchCase& c) { return c.dicom ? c.series.patientId : ""; }
std::string study(const BatchCase& c) { return c.dicom ? c.series.studyUid : ""; }
std::string series(const BatchCase& c) { return c.dicom ? c.series.seriesUid : c.volume; }

}  // namespace

void writeSummary(const std::string& outputDir, const std::vector<BatchCase>& cases,
                  const std::vector<CaseResult>& results) {
  std::ostringstream c, j;
  c << "patient,study,series,description,modality,size,spacing_mm,status,reason,phases,volumes_mm3,tetrahedra,"
       "seconds,peak_mb,output\n";
  j << "[\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const BatchCase& k = cases[i];
    const CaseResult& r = results[i];
    const std::string description = k.dicom ? k.series.description : "";
    const std::string modality = k.dicom ? k.series.modality : "";
    c << csv(patient(k)) << ',' << csv(study(k)) << ',' << csv(series(k)) << ',' << csv(description) << ','
      << csv(modality) << ',' << k.sizeText() << ',' << k.spacingText() << ',' << statusName(r.status) << ','
      << csv(r.reason) << ',' << r.phases << ',' << r.volumesMM3 << ',' << r.tetrahedra << ',' << r.seconds << ','
      << r.peakMB << ',' << csv(k.outputDir) << '\n';
    j << "  {\"patient\": " << json(patient(k)) << ", \"study\": " << json(study(k)) << ", \"series\": "
      << json(series(k)) << ", \"description\": " << json(description) << ", \"modality\": " << json(modality)
      << ", \"size\": " << json(k.sizeText()) << ", \"spacing_mm\": " << json(k.spacingText())
      << ", \"status\": " << json(statusName(r.status)) << ", \"reason\": " << json(r.reason)
      << ", \"phases\": " << r.phases << ", \"volumes_mm3\": " << json(r.volumesMM3)
      << ", \"tetrahedra\": " << r.tetrahedra << ", \"seconds\": " << r.seconds << ", \"peak_mb\": " << r.peakMB
      << ", \"output\": " << json(k.outputDir) << "}" << (i + 1 < cases.size() ? "," : "") << "\n";
  }
  j << "]\n";
  writeFileAtomically((fs::path(outputDir) / "summary.csv").string(), [&](std::ostream& out) { out << c.str(); });
  writeFileAtomically((fs::path(outputDir) / "summary.json").string(), [&](std::ostream& out) { out << j.str(); });
}

void writeInventory(const std::string& outputDir, const std::vector<BatchCase>& cases) {
  std::ostringstream c;
  c << "case,patient,study,series,description,modality,size,spacing_mm,files,decision,reason,estimate_mb,"
       "estimate_minutes,output\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const BatchCase& k = cases[i];
    c << i + 1 << ',' << csv(patient(k)) << ',' << csv(study(k)) << ',' << csv(series(k)) << ','
      << csv(k.dicom ? k.series.description : "") << ',' << csv(k.dicom ? k.series.modality : "") << ','
      << k.sizeText() << ',' << k.spacingText() << ',' << (k.dicom ? k.series.files.size() : 1) << ','
      << (k.segment ? "segment" : "skip") << ',' << csv(k.reason) << ',' << k.estimateMB << ','
      << k.estimateMinutes << ',' << csv(k.outputDir) << '\n';
  }
  writeFileAtomically((fs::path(outputDir) / "inventory.csv").string(), [&](std::ostream& out) { out << c.str(); });
}

}  // namespace dsc::batch
