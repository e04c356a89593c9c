#include "CaseResult.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <system_error>

#include "dsc/Error.h"

namespace dsc::batch {
namespace {

namespace fs = std::filesystem;

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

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
  const fs::path target = fs::path(caseDir) / (done ? kDoneMarker : kFailedMarker);
  const fs::path temp = fs::path(caseDir) / (std::string(".dscbatch-tmp-") + std::to_string(::getpid()));
  {
    std::ofstream out(temp);
    out << "reason=" << oneLine(r.reason) << "\nphases=" << r.phases << "\nvolumes_mm3=" << r.volumesMM3
        << "\ntetrahedra=" << r.tetrahedra << "\nseconds=" << r.seconds << "\npeak_mb=" << r.peakMB << "\n";
    out.flush();
    if (!out) throw OutputError(temp.string() + ": cannot write the case's marker");
  }
  std::error_code ec;
  fs::rename(temp, target, ec);
  if (ec) throw OutputError(target.string() + ": cannot write the case's marker (" + ec.message() + ")");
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
