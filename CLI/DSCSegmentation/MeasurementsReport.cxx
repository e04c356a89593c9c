#include "MeasurementsReport.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "dsc/Error.h"
#include "dsc/StagedFile.h"

namespace dsc::cli {

PhaseMeasurements phaseMeasurements(int phases, const itk::DSCMeshMeasures& m) {
  PhaseMeasurements p;
  const std::size_t n = static_cast<std::size_t>(phases);
  p.volume.assign(n, 0.0);
  for (std::size_t k = 0; k < n && k < m.volumes.size(); ++k) p.volume[k] = m.volumes[k];
  for (double v : m.volumes) p.totalVolume += v;
  p.interfaceArea.assign(n, 0.0);
  for (const auto& patch : m.interfaceAreas) {
    if (static_cast<std::size_t>(patch.a) < n) p.interfaceArea[patch.a] += patch.area;
    if (static_cast<std::size_t>(patch.b) < n) p.interfaceArea[patch.b] += patch.area;
  }
  p.volumeFraction.assign(n, 0.0);
  p.specificSurfacePerPhaseVolume.assign(n, 0.0);
  p.specificSurfacePerTotalVolume.assign(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    if (p.totalVolume > 0.0) {
      p.volumeFraction[k] = p.volume[k] / p.totalVolume;
      p.specificSurfacePerTotalVolume[k] = p.interfaceArea[k] / p.totalVolume;
    }
    if (p.volume[k] > 0.0) p.specificSurfacePerPhaseVolume[k] = p.interfaceArea[k] / p.volume[k];
  }
  p.components.assign(n, 0);
  for (std::size_t k = 0; k < n && k < m.components.size(); ++k) p.components[k] = m.components[k];
  return p;
}

std::string joinedLabels(const std::vector<Label>& labels) {
  std::string s;
  for (std::size_t i = 0; i < labels.size(); ++i) s += (i ? "-" : "") + std::to_string(labels[i]);
  return s;
}

namespace {

std::string phaseName(const SegmentationOptions& o, std::size_t k) {
  return k < o.phaseNames.size() ? o.phaseNames[k] : "phase_" + std::to_string(k);
}

// A CSV field: quoted (with "" for ") when it holds a comma, quote or line break.
std::string field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

class CsvTable {
 public:
  explicit CsvTable(const SegmentationOptions& o) : options_(o) {
    text_ << std::setprecision(10) << "quantity,phases,names,value,unit\n";
  }
  void row(const char* quantity, const std::vector<Label>& labels, double value, const char* unit) {
    std::string names;
    for (std::size_t i = 0; i < labels.size(); ++i) names += (i ? "-" : "") + phaseName(options_, labels[i]);
    text_ << quantity << ',' << joinedLabels(labels) << ',' << field(names) << ',';
    if (std::isfinite(value)) text_ << value;
    text_ << ',' << unit << '\n';
  }
  std::string str() const { return text_.str(); }

 private:
  const SegmentationOptions& options_;
  std::ostringstream text_;
};

}  // namespace

void writeMeasurementsCsv(const std::string& path, const SegmentationOptions& o, const itk::DSCMeshMeasures& m) {
  const PhaseMeasurements p = phaseMeasurements(o.phases, m);
  CsvTable t(o);
  t.row("total_volume", {}, p.totalVolume, "mm^3");
  for (int k = 0; k < o.phases; ++k) {
    const std::vector<Label> l{static_cast<Label>(k)};
    t.row("volume", l, p.volume[k], "mm^3");
    t.row("volume_fraction", l, p.volumeFraction[k], "1");
    t.row("phase_interface_area", l, p.interfaceArea[k], "mm^2");
    t.row("specific_surface_area_per_phase_volume", l, p.specificSurfacePerPhaseVolume[k], "1/mm");
    t.row("specific_surface_area_per_total_volume", l, p.specificSurfacePerTotalVolume[k], "1/mm");
    t.row("components", l, p.components[k], "1");
  }
  for (const auto& patch : m.interfaceAreas) t.row("interface_area", {patch.a, patch.b}, patch.area, "mm^2");
  for (const auto& j : m.junctionLines) t.row("junction_length", j.labels, j.length, "mm");
  t.row("total_junction_length", {}, m.junctionLength, "mm");

  const std::string text = t.str();
  writeFileAtomically(path, [&](std::ostream& file) { file << text; });
}

}  // namespace dsc::cli
