// The default phase names and colours, so that every export names and colours a label
// the same way when the caller gives no PhaseInfo for it.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "dsc/TetMesh.h"

namespace dsc {

// Colour of label `label` (>= 0) in the default palette, RGBA in [0, 1], alpha 1.
// Label 0 (the darkest phase, usually background) is dark grey; labels 1..12 take a
// fixed table of well-separated hues (documented in Documentation/Exports.md); higher
// labels repeat the table. Fixed, so that the same label looks the same in every file.
std::array<double, 4> defaultPhaseColour(int label);

// `count` phases: name names[k] when given and not empty, else "phase_<k>"; colour
// defaultPhaseColour(k). Throws ParameterError for a negative count.
std::vector<PhaseInfo> defaultPhases(int count, const std::vector<std::string>& names = {});

// The phase of `label` in `mesh`: mesh.phases[label] when present (an empty name
// becomes "phase_<label>"), otherwise the default phase for that label.
PhaseInfo phaseOf(const TetMesh& mesh, int label);

}  // namespace dsc
