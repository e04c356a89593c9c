#include "dsc/io/DicomInventory.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <system_error>

#include "DicomFileCheck.h"
#include "SliceStack.h"
#include "dsc/Error.h"

namespace dsc {
namespace {

namespace fs = std::filesystem;

std::vector<double> numbers(const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, '\\')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || !std::isfinite(v)) return {};
    out.push_back(v);
  }
  return out;
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

struct Slice {
  std::string path;
  detail::DicomFileCheck check;
  std::string value(std::uint32_t tag) const {
    const auto it = check.values.find(tag);
    return it == check.values.end() ? std::string() : it->second;
  }
};

// The slices' poses from their tags, sorted along the normal, with the median gap
// between neighbours; false where a slice lacks its position or orientation (then the
// reader decides).
bool slicePoses(const std::vector<const Slice*>& slices, std::vector<detail::SlicePose>& poses, double& medianGap) {
  poses.clear();
  for (const Slice* s : slices) {
    const std::vector<double> p = numbers(s->value(0x00200032u)), o = numbers(s->value(0x00200037u));
    if (p.size() != 3 || o.size() != 6) return false;
    poses.push_back({{p[0], p[1], p[2]}, {o[0], o[1], o[2]}, {o[3], o[4], o[5]}});
  }
  const auto& r = poses.front().row;
  const auto& c = poses.front().column;
  const double n[3] = {r[1] * c[2] - r[2] * c[1], r[2] * c[0] - r[0] * c[2], r[0] * c[1] - r[1] * c[0]};
  auto along = [&](const detail::SlicePose& s) { return s.position[0] * n[0] + s.position[1] * n[1] + s.position[2] * n[2]; };
  std::sort(poses.begin(), poses.end(), [&](const auto& a, const auto& b) { return along(a) < along(b); });
  std::vector<double> gaps;
  for (std::size_t i = 1; i < poses.size(); ++i) gaps.push_back(along(poses[i]) - along(poses[i - 1]));
  medianGap = 0.0;
  if (!gaps.empty()) {
    std::nth_element(gaps.begin(), gaps.begin() + static_cast<long>(gaps.size() / 2), gaps.end());
    medianGap = gaps[gaps.size() / 2];
  }
  return true;
}

}  // namespace

std::vector<DicomSeriesRecord> inventoryDicomTree(const std::string& root, const DicomInventoryParameters& p) {
  std::error_code ec;
  if (!fs::is_directory(root, ec)) throw InputError(root + ": not a directory");
  std::vector<std::string> paths;
  fs::recursive_directory_iterator it(root, fs::directory_options::skip_permission_denied, ec);
  if (ec) throw InputError(root + ": cannot be read (" + ec.message() + ")");
  for (const fs::recursive_directory_iterator end; it != end; it.increment(ec)) {
    if (ec) break;
    if (it->is_regular_file(ec) && !it->is_symlink(ec)) paths.push_back(it->path().string());
  }
  std::sort(paths.begin(), paths.end());

  std::vector<Slice> slices;
  for (const std::string& path : paths) {
    Slice s{path, detail::checkDicomFile(path)};
    if (s.check.dicom) slices.push_back(std::move(s));
  }
  std::map<std::string, std::vector<const Slice*>> byUid;
  std::vector<std::string> order;
  for (const Slice& s : slices) {
    const std::string uid = s.value(0x0020000Eu);
    if (uid.empty()) continue;
    if (byUid.find(uid) == byUid.end()) order.push_back(uid);
    byUid[uid].push_back(&s);
  }

  std::vector<DicomSeriesRecord> out;
  for (const std::string& uid : order) {
    const std::vector<const Slice*>& group = byUid[uid];
    const Slice& first = *group.front();
    DicomSeriesRecord r;
    r.seriesUid = uid;
    r.patientId = first.value(0x00100020u);
    r.studyUid = first.value(0x0020000Du);
    r.description = first.value(0x0008103Eu);
    r.modality = first.value(0x00080060u);
    r.imageType = first.value(0x00080008u);
    for (const Slice* s : group) r.files.push_back(s->path);
    r.rows = std::atoi(first.value(0x00280010u).c_str());
    r.columns = std::atoi(first.value(0x00280011u).c_str());
    const std::vector<double> ps = numbers(first.value(0x00280030u));
    if (ps.size() == 2) r.pixelSpacing = {ps[0], ps[1]};
    std::vector<detail::SlicePose> poses;
    const bool posed = slicePoses(group, poses, r.sliceGap);

    auto skip = [&](const std::string& why) {
      if (r.segment) {
        r.segment = false;
        r.reason = why;
      }
    };
    for (const Slice* s : group)
      if (!s->check.problem.empty())
        skip("unreadable file " + fs::path(s->path).filename().string() + ": " + s->check.problem);
    const std::string type = upper(r.imageType);
    if (type.rfind("DERIVED", 0) == 0) skip("a derived image (ImageType " + r.imageType + ")");
    if (type.find("LOCALIZER") != std::string::npos || type.find("SCOUT") != std::string::npos)
      skip("a localizer (ImageType " + r.imageType + ")");
    for (const Slice* s : group)
      if (s->value(0x00280010u) != first.value(0x00280010u) || s->value(0x00280011u) != first.value(0x00280011u))
        skip("its slices differ in size");
    if (posed && r.segment)
      if (const std::string problem = detail::sliceStackProblem(poses); !problem.empty()) skip(problem);
    if (group.size() < p.minSlices)
      skip(std::to_string(group.size()) + (group.size() == 1 ? " slice" : " slices") + ", fewer than the " +
           std::to_string(p.minSlices) + " a volume needs");
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace dsc
