// The materials measurements of a segmentation: per-phase volume and volume fraction,
// interface area per phase pair, specific surface areas, junction (triple line) length
// per phase set and connected components, as one table. The --measurements CSV writes
// it; the --stats JSON reports the same numbers. Format: Documentation/Measurements.md.
#pragma once

#include <string>
#include <vector>

#include "SegmentationOptions.h"
#include "itkDSCMeshObject.h"

namespace dsc::cli {

// The quantities derived from the mesh measures, per phase (index = label, size = phases).
struct PhaseMeasurements {
  double totalVolume = 0.0;             // mm^3, the meshed region (sum of phase volumes)
  std::vector<double> volume;           // mm^3
  std::vector<double> volumeFraction;   // volume / totalVolume
  std::vector<double> interfaceArea;    // mm^2, all interfaces of the phase (box faces excluded)
  std::vector<double> specificSurfacePerPhaseVolume;  // 1/mm, interfaceArea / volume (0 if no volume)
  std::vector<double> specificSurfacePerTotalVolume;  // 1/mm, interfaceArea / totalVolume
  std::vector<int> components;          // face-connected components
};
PhaseMeasurements phaseMeasurements(int phases, const itk::DSCMeshMeasures& m);

// "0-1-2": labels joined by '-'.
std::string joinedLabels(const std::vector<Label>& labels);

// Writes the CSV (header quantity,phases,names,value,unit) atomically (temporary file,
// then rename). Throws OutputError.
void writeMeasurementsCsv(const std::string& path, const SegmentationOptions& options,
                          const itk::DSCMeshMeasures& m);

}  // namespace dsc::cli
