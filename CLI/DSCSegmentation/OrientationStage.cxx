#include "OrientationStage.h"

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "CommaList.h"
#include "dsc/Error.h"

namespace dsc::cli {

namespace {

double number(const std::string& text, const std::string& entry) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
    throw ParameterError("--orientation-directions: '" + entry + "' is neither an angle in degrees nor x:y:z");
  return v;
}

// The averaging the maps used, for the note on stderr.
std::string averagingText(const OrientationMaps& maps) {
  std::ostringstream text;
  if (maps.planeAlongMm > 0.0)
    text << maps.planeAlongMm << " mm along and " << maps.planeAcrossMm << " mm across the plane normal to ("
         << std::setprecision(3) << maps.planeNormal[0] + 0.0 << ", " << maps.planeNormal[1] + 0.0 << ", "
         << maps.planeNormal[2] + 0.0 << ") LPS";
  else
    text << maps.averagingMm << " mm";
  return text.str();
}

}  // namespace

OrientationParameters orientationParameters(const SegmentationOptions& o, const ImageGeometry& geometry) {
  OrientationParameters p;
  p.classes = o.orientationClasses;
  for (const std::string& entry : o.orientationDirections) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (std::size_t colon; (colon = entry.find(':', start)) != std::string::npos; start = colon + 1)
      parts.push_back(entry.substr(start, colon - start));
    parts.push_back(entry.substr(start));
    if (parts.size() == 1) {
      p.directions.push_back(inPlaneDirection(number(parts[0], entry), geometry));
    } else if (parts.size() == 3) {
      p.directions.push_back({number(parts[0], entry), number(parts[1], entry), number(parts[2], entry)});
    } else {
      throw ParameterError("--orientation-directions: '" + entry + "' is neither an angle in degrees nor x:y:z");
    }
  }
  p.sigmaMm = o.orientationSigma;
  p.rhoMm = o.orientationRho;
  p.averagingMm = o.orientationAveraging;
  p.planeAlongMm = o.orientationPlaneAlong;
  p.planeAcrossMm = o.orientationPlaneAcross;
  p.memoryLimitMB = o.memoryLimit;
  try {
    p.matrix = matrixPhaseNamed(o.matrixPhase);
  } catch (const ParameterError& e) {
    throw ParameterError(std::string("--matrix-phase: ") + e.what());
  }
  try {
    validate(p);
  } catch (const ParameterError& e) {
    std::string text = e.what();
    const std::string prefix = "orientation: ";
    if (text.rfind(prefix, 0) == 0) text = text.substr(prefix.size());
    throw ParameterError((o.orientationDirections.empty() ? "--orientation: " : "--orientation-directions: ") + text);
  }
  return p;
}

int orientationPhaseCount(const SegmentationOptions& o) {
  const int directions = o.orientationDirections.empty() ? o.orientationClasses
                                                         : static_cast<int>(o.orientationDirections.size());
  return directions + (o.matrixPhase == "none" ? 0 : 1);
}

std::vector<std::string> probabilityOutputPaths(const std::string& prefix, int count) {
  std::string stem = prefix, extension = ".nrrd";
  for (const char* e : {".nii.gz", ".nrrd", ".nii", ".mha"}) {
    const std::string ext = e;
    if (prefix.size() > ext.size() && prefix.compare(prefix.size() - ext.size(), ext.size(), ext) == 0) {
      stem = prefix.substr(0, prefix.size() - ext.size());
      extension = ext;
      break;
    }
  }
  std::vector<std::string> out;
  for (int k = 1; k <= count; ++k) out.push_back(stem + std::to_string(k) + extension);
  return out;
}

OrientationMaps makeOrientationMaps(const SegmentationOptions& o, const FloatVolume& rescaled,
                                    ProgressReporter* progress) {
  const OrientationParameters p = orientationParameters(o, rescaled.geometry);
  OrientationMaps maps;
  try {
    maps = orientationProbabilityMaps(rescaled, p, [&](double fraction) {
      if (progress) progress->stageProgress(fraction);
      throwIfCancelled();
    });
  } catch (const InputError& e) {
    throw InputError(o.input + ": " + e.what());
  }
  if (!o.quiet) {
    std::cerr << "DSCSegmentation: fibre directions (sigma " << maps.sigmaMm << " mm, rho " << maps.rhoMm
              << " mm, averaging " << averagingText(maps) << "):";
    for (std::size_t k = 0; k < maps.directions.size(); ++k)
      std::cerr << (k ? "; " : " ") << "phase " << k + (maps.matrixMap == 0 ? 1 : 0) << " "
                << describeDirection(maps.directions[k], rescaled.geometry);
    if (maps.matrixMap == 0) std::cerr << "; phase 0 the matrix";
    std::cerr << std::endl;
  }
  return maps;
}

}  // namespace dsc::cli
