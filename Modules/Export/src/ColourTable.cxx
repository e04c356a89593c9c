#include "dsc/export/ColourTable.h"

#include <cmath>

#include "dsc/StagedFile.h"

namespace dsc {
namespace {

int toByte(double c) {
  const double clamped = c < 0.0 ? 0.0 : (c > 1.0 ? 1.0 : c);
  return static_cast<int>(std::lround(clamped * 255.0));
}

}  // namespace

void writeColourTable(const std::vector<PhaseInfo>& phases, const std::string& path) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "# 3D Slicer colour table written by DSCSeg\n"
        << "# " << phases.size() << " phases; columns: label name R G B A (0-255)\n";
    for (std::size_t k = 0; k < phases.size(); ++k) {
      // Slicer splits lines on whitespace, so a name must be one token.
      std::string name = phases[k].name.empty() ? "phase_" + std::to_string(k) : phases[k].name;
      for (char& c : name) {
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r') c = '_';
      }
      const auto& c = phases[k].rgba;
      out << k << ' ' << name << ' ' << toByte(c[0]) << ' ' << toByte(c[1]) << ' ' << toByte(c[2]) << ' '
          << toByte(c[3]) << '\n';
    }
  });
}

}  // namespace dsc
