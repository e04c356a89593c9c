// The --stats JSON: what the segmentation found and what it cost.
#pragma once

#include <string>

#include "SegmentationRun.h"
#include "itkDSCMeshObject.h"

namespace dsc::cli {

// Writes atomically (temporary file, then rename). Throws OutputError.
void writeStatsJson(const std::string& path, const SegmentationOptions& options,
                    const SegmentationOutput& out);

}  // namespace dsc::cli
