// 3D Slicer colour tables, written beside a label map so that Slicer shows the phase
// names and colours.
#pragma once

#include <string>
#include <vector>

#include "dsc/TetMesh.h"

namespace dsc {

// Writes a Slicer colour table (.ctbl or .txt): '#' comment lines, then one line
// "label name R G B A" per phase (label = index in `phases`, RGBA as 0..255 integers,
// spaces in names replaced by '_', as Slicer splits on whitespace). Atomic: a failure
// leaves no file. Throws OutputError("<path>: <problem>").
void writeColourTable(const std::vector<PhaseInfo>& phases, const std::string& path);

}  // namespace dsc
