#include "dsc/export/PhasePalette.h"

#include "dsc/Error.h"

namespace dsc {
namespace {

// 0-255 RGB. Label 0 is dark grey (background, usually hidden); 1-7 are the Okabe-Ito
// colour-blind-safe hues, 8-12 further distinct hues.
constexpr int kPalette[13][3] = {
    {77, 77, 77},    {230, 159, 0},   {86, 180, 233},  {0, 158, 115},   {240, 228, 66},
    {0, 114, 178},   {213, 94, 0},    {204, 121, 167}, {166, 86, 40},   {153, 153, 255},
    {102, 194, 165}, {255, 127, 127}, {178, 223, 138}};
constexpr int kHues = 12;

}  // namespace

std::array<double, 4> defaultPhaseColour(int label) {
  const int row = label <= 0 ? 0 : 1 + (label - 1) % kHues;
  return {kPalette[row][0] / 255.0, kPalette[row][1] / 255.0, kPalette[row][2] / 255.0, 1.0};
}

std::vector<PhaseInfo> defaultPhases(int count, const std::vector<std::string>& names) {
  if (count < 0) throw ParameterError("defaultPhases: negative phase count " + std::to_string(count));
  std::vector<PhaseInfo> phases(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    const auto i = static_cast<std::size_t>(k);
    phases[i].name = i < names.size() && !names[i].empty() ? names[i] : "phase_" + std::to_string(k);
    phases[i].rgba = defaultPhaseColour(k);
  }
  return phases;
}

PhaseInfo phaseOf(const TetMesh& mesh, int label) {
  if (label >= 0 && static_cast<std::size_t>(label) < mesh.phases.size()) {
    PhaseInfo p = mesh.phases[static_cast<std::size_t>(label)];
    if (p.name.empty()) p.name = "phase_" + std::to_string(label);
    return p;
  }
  return PhaseInfo{"phase_" + std::to_string(label), defaultPhaseColour(label)};
}

}  // namespace dsc
