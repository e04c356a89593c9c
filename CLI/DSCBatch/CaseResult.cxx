#include "CaseResult.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <system_error>

#include "dsc/OneLine.h"
#include "dsc/StagedFile.h"

namespace dsc::batch {
namespace {

namespace fs = std::filesystem;

}  // namespace

const char* statusName(CaseResult::Status s) {
  switch (s) {
    case CaseResult::Status::Done: return "done";
    case CaseResult::Status::Skipped: return "skipped";
    case CaseResult::Status::Failed: return "failed";
    case CaseResult::Status::Interrupted: return "interrupted";
  }
  return "?";
}

void writeMarker(const std::string& caseDir, const CaseResult& r) {
  const bool done = r.status == CaseResult::Status::Done;
  writeFileAtomically((fs::path(caseDir) / (done ? kDoneMarker : kFailedMarker)).string(), [&](std::ostream& out) {
    out << "reason=" << oneLine(r.reason) << "\nphases=" << r.phases << "\nvolumes_mm3=" << r.volumesMM3
        << "\ntetrahedra=" << r.tetrahedra << "\nseconds=" << r.seconds << "\npeak_mb=" << r.peakMB << "\n";
  });
  std::error_code ec;
  fs::remove(fs::path(caseDir) / (done ? kFailedMarker : kDoneMarker), ec);
}

std::optional<CaseResult> readMarker(const std::string& caseDir) {
  for (const bool done : {true, false}) {
    std::ifstream in(fs::path(caseDir) / (done ? kDoneMarker : kFailedMarker));
    if (!in) continue;
    std::map<std::string, std::string> kv;
    for (std::string line; std::getline(in, line);)
      if (const auto eq = line.find('='); eq != std::string::npos) kv[line.substr(0, eq)] = line.substr(eq + 1);
    CaseResult r;
    r.status = done ? CaseResult::Status::Done : CaseResult::Status::Failed;
    r.reason = kv["reason"];
    r.phases = std::atoi(kv["phases"].c_str());
    r.volumesMM3 = kv["volumes_mm3"];
    r.tetrahedra = std::atol(kv["tetrahedra"].c_str());
    r.seconds = std::atof(kv["seconds"].c_str());
    r.peakMB = std::atol(kv["peak_mb"].c_str());
    r.earlierRun = true;
    return r;
  }
  return std::nullopt;
}

void clearMarkers(const std::string& caseDir) {
  std::error_code ec;
  fs::remove(fs::path(caseDir) / kDoneMarker, ec);
  fs::remove(fs::path(caseDir) / kFailedMarker, ec);
}

}  // namespace dsc::batch
