// The --stats JSON: what the segmentation found and what it cost.
#pragma once

#include <string>

#include "SegmentationRun.h"
#include "dsc/orientation/OrientationMaps.h"
#include "itkDSCMeshObject.h"

namespace dsc::cli {

// Writes atomically (temporary file, then rename). Throws OutputError. orientation: the
// maps' directions and scales of an --orientation run (its maps may be gone), or null.
void writeStatsJson(const std::string& path, const SegmentationOptions& options, const SegmentationOutput& out,
                    const OrientationMaps* orientation = nullptr);

}  // namespace dsc::cli
