#include "StatsReport.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "MeasurementsReport.h"
#include "dsc/Error.h"
#include "dsc/Parallel.h"
#include "dsc/StagedFile.h"

namespace dsc::cli {

namespace {

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') q += '\\';
    if (static_cast<unsigned char>(ch) >= 0x20) q += ch;
  }
  return q + "\"";
}

std::string num(double x) {
  if (!std::isfinite(x)) return "null";
  std::ostringstream os;
  os << std::setprecision(10) << x;
  return os.str();
}

std::string phaseName(const SegmentationOptions& o, int k) {
  return k < static_cast<int>(o.phaseNames.size()) ? o.phaseNames[k] : "phase_" + std::to_string(k);
}

}  // namespace

void writeStatsJson(const std::string& path, const SegmentationOptions& o, const SegmentationOutput& out,
                    const OrientationMaps* orientation) {
  const itk::DSCMeshMeasures& m = out.measures;
  const PhaseMeasurements pm = phaseMeasurements(o.phases, m);
  std::ostringstream js;
  js << "{\n  \"input\": " << quoted(o.input) << ",\n";
  js << "  \"model\": " << quoted(o.probabilityModel() ? "probability" : "intensity") << ",\n";
  js << "  \"parameters\": {\"phases\": " << o.phases << ", \"alpha\": " << num(o.alpha)
     << ", \"blur_mm\": " << num(o.blurSigma) << ", \"edge_length_mm\": " << num(o.edgeLength)
     << ", \"max_iterations\": " << o.maxIterations
     << ", \"relabel_interval\": " << o.relabelInterval << ", \"init\": "
     << quoted(o.initialLabels.empty() ? initialisationName(o.initialisation) : "labels")
     << ", \"initial_labels\": " << (o.initialLabels.empty() ? std::string("null") : quoted(o.initialLabels))
     << ", \"fairing\": " << (o.fairing ? "true" : "false") << ", \"sampling\": " << quoted(samplingName(o.sampling))
     << ", \"thin_layers\": " << (o.thinLayers ? "true" : "false")
     << ", \"threads\": " << usableThreads(o.threads) << "},\n";
  if (orientation) {  // what the orientation filter used and found
    const int first = orientation->matrixMap == 0 ? 1 : 0;
    js << "  \"orientation\": {\"sigma_mm\": " << num(orientation->sigmaMm) << ", \"rho_mm\": " << num(orientation->rhoMm)
       << ", \"averaging_mm\": " << num(orientation->averagingMm) << ", \"plane\": ";
    const auto component = [](double x) { return num(x + 0.0); };  // -0 as 0
    if (orientation->planeAlongMm > 0.0) {
      const auto& n = orientation->planeNormal;
      js << "{\"normal_lps\": [" << component(n[0]) << ", " << component(n[1]) << ", " << component(n[2])
         << "], \"along_mm\": " << num(orientation->planeAlongMm)
         << ", \"across_mm\": " << num(orientation->planeAcrossMm) << "}";
    } else {
      js << "null";
    }
    js << ", \"matrix_label\": " << (orientation->matrixMap == 0 ? "0" : "null") << ", \"directions\": [";
    for (std::size_t k = 0; k < orientation->directions.size(); ++k) {
      const auto& d = orientation->directions[k];
      js << (k ? ", " : "") << "{\"label\": " << first + static_cast<int>(k) << ", \"lps\": [" << component(d[0])
         << ", " << component(d[1]) << ", " << component(d[2]) << "]}";
    }
    js << "], \"arg_max_fractions\": [";
    for (std::size_t k = 0; k < orientation->fractions.size(); ++k) js << (k ? ", " : "") << num(orientation->fractions[k]);
    js << "]},\n";
  }
  js << "  \"total_volume_mm3\": " << num(pm.totalVolume) << ",\n";
  js << "  \"phases\": [\n";
  for (int k = 0; k < o.phases; ++k) {
    js << "    {\"label\": " << k << ", \"name\": " << quoted(phaseName(o, k))
       << ", \"mean\": " << (k < static_cast<int>(out.means.size()) && !o.probabilityModel() ? num(out.means[k]) : "null")
       << ", \"volume_mm3\": " << num(pm.volume[k]) << ", \"volume_fraction\": " << num(pm.volumeFraction[k])
       << ", \"interface_area_mm2\": " << num(pm.interfaceArea[k])
       << ", \"specific_surface_area_per_phase_volume_per_mm\": " << num(pm.specificSurfacePerPhaseVolume[k])
       << ", \"specific_surface_area_per_total_volume_per_mm\": " << num(pm.specificSurfacePerTotalVolume[k])
       << ", \"components\": " << pm.components[k] << "}"
       << (k + 1 < o.phases ? "," : "") << "\n";
  }
  js << "  ],\n  \"interfaces\": [\n";
  for (std::size_t i = 0; i < m.interfaceAreas.size(); ++i)
    js << "    {\"phases\": [" << m.interfaceAreas[i].a << ", " << m.interfaceAreas[i].b
       << "], \"area_mm2\": " << num(m.interfaceAreas[i].area) << "}"
       << (i + 1 < m.interfaceAreas.size() ? "," : "") << "\n";
  const SegmentationStats& s = out.stats;
  js << "  ],\n  \"junction_length_mm\": " << num(m.junctionLength) << ",\n";
  js << "  \"junctions\": [\n";
  for (std::size_t i = 0; i < m.junctionLines.size(); ++i) {
    js << "    {\"phases\": [";
    for (std::size_t j = 0; j < m.junctionLines[i].labels.size(); ++j)
      js << (j ? ", " : "") << m.junctionLines[i].labels[j];
    js << "], \"key\": " << quoted(joinedLabels(m.junctionLines[i].labels))
       << ", \"length_mm\": " << num(m.junctionLines[i].length) << "}"
       << (i + 1 < m.junctionLines.size() ? "," : "") << "\n";
  }
  js << "  ],\n";
  js << "  \"iterations\": " << s.iterations << ",\n  \"converged\": " << (s.converged ? "true" : "false") << ",\n";
  js << "  \"seconds\": {\"total\": " << num(out.seconds) << ", \"start\": " << num(s.secondsStart)
     << ", \"forces\": " << num(s.secondsForces)
     << ", \"mesh\": " << num(s.secondsMesh) << ", \"relabelling\": " << num(s.secondsRelabel)
     << ", \"labelling\": " << num(s.secondsLabelling) << ", \"fairing\": " << num(s.secondsFairing)
     << ", \"quality_pass\": " << num(s.secondsQualityPass) << "},\n";
  js << "  \"memory_estimate_mb\": " << num(s.memoryEstimateMB) << ",\n";
  // What the image's own statistics made of the defaults (intensity model).
  js << "  \"image_model\": {\"noise_sigma\": " << num(s.imageModel.noiseSigma)
     << ", \"min_contrast\": " << num(s.imageModel.minContrast) << ", \"mixedness\": "
     << (std::isfinite(s.imageModel.mixedness) ? num(s.imageModel.mixedness) : std::string("null"))
     << ", \"transition_voxels\": " << s.imageModel.transitionVoxels
     << ", \"sampling\": " << quoted(s.nearestSampling ? "nearest" : "linear")
     << ", \"edge_length_mm\": " << num(s.edgeLength) << "},\n";
  js << "  \"interface_fairing\": {\"triangles\": " << s.fairing.triangles << ", \"moved_vertices\": "
     << s.fairing.movedVertices << ", \"mean_displacement_mm\": " << num(s.fairing.meanDisplacement)
     << ", \"unfinished\": " << s.fairing.unfinished << "},\n";
  js << "  \"tetrahedra\": {\"initial\": " << s.initialTetrahedra << ", \"final\": " << out.mesh.tets.size()
     << "},\n  \"points\": " << out.mesh.points.size() << ",\n";
  js << "  \"interface_triangles\": " << m.interfaceTriangles << ",\n";
  // --fem-quality: "tetrahedra.final" and "points" are the FEM mesh's; the measures here
  // and below are the segmentation mesh's (the FEM pass keeps its interfaces exactly).
  if (out.fem.applied)
    js << "  \"fem_quality\": {\"tetgen_switches\": " << quoted(out.fem.tetgenSwitches)
       << ", \"tetrahedra_before\": " << out.fem.tetrahedraBefore << ", \"tetrahedra_after\": " << out.fem.tetrahedraAfter
       << ", \"dihedral_degrees_before\": [" << num(out.fem.minDihedralBefore) << ", " << num(out.fem.maxDihedralBefore)
       << "], \"dihedral_degrees_after\": [" << num(out.fem.minDihedralAfter) << ", " << num(out.fem.maxDihedralAfter)
       << "], \"boundary_edges_split\": " << out.fem.boundarySplits << ", \"sliver_removal\": {\"bad_before\": "
       << out.fem.slivers << ", \"bad_after\": " << out.fem.sliversLeft << ", \"forced\": " << out.fem.sliversForced
       << ", \"steiner_points\": " << out.fem.steinerPoints << ", \"edge_removals\": " << out.fem.edgeRemovals
       << ", \"face_flips\": " << out.fem.faceFlips << ", \"vertices_moved\": " << out.fem.verticesMoved
       << "}, \"seconds\": " << num(out.fem.seconds) << "},\n";
  js << "  \"quality\": {\"min\": " << num(m.quality.minQuality) << ", \"mean\": " << num(m.quality.meanQuality)
     << "},\n";
  js << "  \"dihedral_degrees\": {\"min\": " << num(m.quality.minDihedral) << ", \"max\": " << num(m.quality.maxDihedral)
     << ", \"mean\": " << num(m.quality.meanDihedral) << ", \"histogram_10deg\": [";
  for (std::size_t b = 0; b < m.quality.dihedralHistogram.size(); ++b)
    js << (b ? ", " : "") << m.quality.dihedralHistogram[b];
  js << "]},\n";
  js << "  \"energy\": {\"external\": " << num(s.energyExternal) << ", \"internal\": " << num(s.energyInternal)
     << "},\n";
  if (!s.phaseCountCandidates.empty()) {  // --phases auto: the counts tried
    js << "  \"phase_count\": {\"phases\": " << s.phases << ", \"candidates\": [";
    for (std::size_t i = 0; i < s.phaseCountCandidates.size(); ++i) {
      const PhaseCountCandidate& c = s.phaseCountCandidates[i];
      js << (i ? ", " : "") << "{\"phases\": " << c.phases << ", \"data_term\": " << num(c.dataTerm)
         << ", \"interface_area\": " << num(c.interfaceArea) << ", \"energy\": " << num(c.energy)
         << ", \"counted\": " << (c.counted ? "true" : "false") << ", \"means\": [";
      for (std::size_t k = 0; k < c.means.size(); ++k) js << (k ? ", " : "") << num(c.means[k]);
      js << "]}";
    }
    js << "]},\n";
  }
  js << "  \"excluded_voxels\": " << s.excludedVoxels << ",\n";
  js << "  \"thin_layer_voxels\": " << s.thinLayerVoxels << ",\n";
  js << "  \"ramp_band_voxels\": " << s.rampBandVoxels << ",\n";
  js << "  \"warnings\": [";
  for (std::size_t i = 0; i < s.warnings.size(); ++i) js << (i ? ", " : "") << quoted(s.warnings[i]);
  js << "]\n}\n";

  const std::string text = js.str();
  writeFileAtomically(path, [&](std::ostream& file) { file << text; });
}

}  // namespace dsc::cli
