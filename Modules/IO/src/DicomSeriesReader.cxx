#include "DicomSeriesReader.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <filesystem>
#include <sstream>

#include <itkGDCMImageIO.h>
#include <itkImageSeriesReader.h>

#include <gdcmSerieHelper.h>

#include "DicomFileCheck.h"
#include "HeaderText.h"
#include "SliceStack.h"
#include "ItkErrorMessage.h"
#include "dsc/io/ItkVolumeConversion.h"
#include "dsc/Error.h"

namespace dsc::detail {
namespace {

std::string tag(itk::GDCMImageIO& io, const char* key) {
  std::string value;
  return io.GetValueFromTag(key, value) ? trim(value) : std::string();
}

// GDCM's grouping of files into series (SeriesInstanceUID refined by the series details
// ITK's GDCMSeriesFileNames uses) and its slice order, over a list of files rather than
// a directory scan.
class FileListSeries : private gdcm::SerieHelper {
 public:
  FileListSeries() {
    SetUseSeriesDetails(true);
    CreateDefaultUniqueSeriesIdentifier();
  }
  void add(const std::string& file) { AddFileName(file); }

  std::vector<std::string> seriesIdentifiers() {
    std::vector<std::string> ids;
    for (gdcm::FileList* set = GetFirstSingleSerieUIDFileSet(); set; set = GetNextSingleSerieUIDFileSet())
      if (!set->empty()) ids.push_back(CreateUniqueSeriesIdentifier(set->front()));
    return ids;
  }

  // The files of series `id`, ordered along the slice normal (or by instance number).
  std::vector<std::string> fileNames(const std::string& id) {
    std::vector<std::string> names;
    for (gdcm::FileList* set = GetFirstSingleSerieUIDFileSet(); set; set = GetNextSingleSerieUIDFileSet()) {
      if (set->empty() || CreateUniqueSeriesIdentifier(set->front()) != id) continue;
      OrderFileList(set);
      for (const auto& f : *set) names.push_back(f->filename);
      break;
    }
    return names;
  }
};

// PixelPaddingValue (0028,0120), and PixelPaddingRangeLimit (0028,0121) if present, as
// the voxel values they become once GDCM has applied the rescale. The tags are stored
// values (US or SS after PixelRepresentation); an implicit-VR file may give a signed
// value as its unsigned bit pattern.
std::optional<std::array<double, 2>> declaredPadding(itk::GDCMImageIO& io) {
  auto stored = [&](const char* key, double& value) {
    const std::string text = tag(io, key);
    if (text.empty()) return false;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || !std::isfinite(v) || v < -32768.0 || v > 65535.0) return false;
    value = v;
    if (tag(io, "0028|0103") == "1" && value > 32767.0) value -= 65536.0;
    return true;
  };
  double first = 0.0;
  if (!stored("0028|0120", first)) return std::nullopt;
  double last = first;
  if (!stored("0028|0121", last)) last = first;
  const double slope = io.GetRescaleSlope(), intercept = io.GetRescaleIntercept();
  double lo = std::min(first, last) * slope + intercept, hi = std::max(first, last) * slope + intercept;
  if (lo > hi) std::swap(lo, hi);  // a negative slope
  const double half = 0.5 * std::abs(slope);
  return std::array<double, 2>{lo - half, hi + half};
}

struct Candidate {
  std::string identifier;  // GDCMSeriesFileNames's series identifier
  std::vector<std::string> files;
  DicomSeriesSummary summary;
};

struct SlicePlacement {
  itk::Vector<double, 3> position;
  itk::Matrix<double, 3, 3> direction;  // columns: row axis, column axis, normal
};

SlicePlacement placement(const std::string& file) {
  auto io = itk::GDCMImageIO::New();
  io->SetFileName(file);
  io->ReadImageInformation();
  SlicePlacement p;
  for (unsigned a = 0; a < 3; ++a) {
    p.position[a] = io->GetOrigin(a);
    const std::vector<double> axis = io->GetDirection(a);
    for (unsigned r = 0; r < 3; ++r) p.direction(r, a) = axis.size() > r ? axis[r] : (r == a ? 1.0 : 0.0);
  }
  return p;
}

// Refuses series whose slices are not an evenly spaced stack along the slice normal.
void checkSliceStack(const std::string& dir, const std::vector<std::string>& files) {
  std::vector<SlicePose> poses;
  for (const auto& f : files) {
    const SlicePlacement p = placement(f);
    SlicePose pose;
    for (unsigned r = 0; r < 3; ++r) {
      pose.position[r] = p.position[r];
      pose.row[r] = p.direction(r, 0);
      pose.column[r] = p.direction(r, 1);
    }
    poses.push_back(pose);
  }
  if (const std::string problem = sliceStackProblem(poses); !problem.empty()) throw InputError(dir + ": " + problem);
}

std::string listSeries(const std::vector<Candidate>& candidates) {
  std::ostringstream os;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    os << (i ? ", " : "") << candidates[i].summary.uid << " (" << candidates[i].files.size() << " slices)";
  }
  return os.str();
}

}  // namespace

LoadedImage readDicomDirectory(const std::string& dir, const ReadOptions& options) {
  // Every file under dir is checked before GDCM sees it, and GDCM is given only the DICOM
  // files that pass: it aborts the process on some hostile files, allocates gigabytes for
  // others, and reads truncated ones as if whole.
  std::vector<std::string> files;
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(
           dir, std::filesystem::directory_options::skip_permission_denied, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    std::error_code typeError;
    if (!it->is_regular_file(typeError)) continue;
    const DicomFileCheck check = checkDicomFile(it->path().string());
    if (!check.problem.empty())
      throw InputError(it->path().string() + ": " + check.problem + " (a truncated or corrupt DICOM file: remove it or repair it)");
    if (check.dicom) files.push_back(it->path().string());
  }
  std::sort(files.begin(), files.end());  // the directory's order is the file system's
  FileListSeries names;
  for (const std::string& f : files) names.add(f);
  const std::vector<std::string> identifiers = names.seriesIdentifiers();
  if (identifiers.empty()) throw InputError(dir + ": directory holds no DICOM series");

  std::vector<Candidate> candidates;
  for (const auto& id : identifiers) {
    Candidate c;
    c.identifier = id;
    c.files = names.fileNames(id);
    if (c.files.empty()) continue;
    auto io = itk::GDCMImageIO::New();
    io->SetFileName(c.files.front());
    try {
      io->ReadImageInformation();
    } catch (const itk::ExceptionObject& e) {
      throw InputError(c.files.front() + ": cannot read the DICOM header: " + describe(e));
    }
    c.summary.uid = tag(*io, "0020|000e");
    if (c.summary.uid.empty()) c.summary.uid = id;
    c.summary.description = tag(*io, "0008|103e");
    c.summary.modality = tag(*io, "0008|0060");
    std::string imageType = tag(*io, "0008|0008");
    std::transform(imageType.begin(), imageType.end(), imageType.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::toupper(ch)); });
    c.summary.localizer = imageType.find("LOCALIZER") != std::string::npos;
    c.summary.sliceCount = c.files.size();
    candidates.push_back(std::move(c));
  }
  if (candidates.empty()) throw InputError(dir + ": directory holds no DICOM series");

  const Candidate* chosen = nullptr;
  if (!options.seriesUid.empty()) {
    for (const auto& c : candidates) {
      if ((c.summary.uid == options.seriesUid || c.identifier == options.seriesUid) &&
          (!chosen || c.files.size() > chosen->files.size())) {
        chosen = &c;
      }
    }
    if (!chosen) {
      throw InputError(dir + ": no series with UID '" + options.seriesUid + "' (found: " + listSeries(candidates) + ")");
    }
  } else {
    for (const auto& c : candidates) {
      if (!c.summary.localizer && (!chosen || c.files.size() > chosen->files.size())) chosen = &c;
    }
    if (!chosen) throw InputError(dir + ": the directory holds only localizer series");
  }
  if (chosen->files.size() < 2) {
    throw InputError(dir + ": series " + chosen->summary.uid + " has a single slice; a 3-D volume is needed");
  }
  checkSliceStack(dir, chosen->files);

  using ImageType = itk::Image<float, 3>;
  auto io = itk::GDCMImageIO::New();  // applies rescale slope/intercept itself
  auto reader = itk::ImageSeriesReader<ImageType>::New();
  reader->SetImageIO(io);
  reader->SetFileNames(chosen->files);
  try {
    reader->Update();
  } catch (const itk::ExceptionObject& e) {
    throw InputError(dir + ": cannot read series " + chosen->summary.uid + ": " + describe(e));
  }
  LoadedImage out;
  out.volume = fromItk(*reader->GetOutput());
  out.info.path = dir;
  out.info.format = "DICOM";
  out.info.pixelType = itk::ImageIOBase::GetComponentTypeAsString(io->GetInternalComponentType());
  out.info.series = chosen->summary;
  if (io->GetRescaleSlope() != 1.0 || io->GetRescaleIntercept() != 0.0) {
    std::ostringstream note;
    note << "rescale slope " << io->GetRescaleSlope() << " and intercept " << io->GetRescaleIntercept()
         << " applied (once, by GDCM)";
    out.info.notes.push_back(note.str());
  }
  for (const auto& c : candidates) out.info.allSeries.push_back(c.summary);
  out.info.declaredPadding = declaredPadding(*io);
  return out;
}

}  // namespace dsc::detail
