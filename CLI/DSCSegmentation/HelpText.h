// DSCSegmentation --help: the options of the parameter table in the groups a user looks
// for (input, model, mesh, outputs, FEM pass, Slicer), with their defaults, and examples.
#pragma once

#include <string>
#include <vector>

namespace dsc::cli {

struct HelpSection {
  std::string title;
  std::vector<std::string> flags;  // long flags of the parameter table, in print order
};

// The sections; every flagged option of the table is in exactly one (a test checks).
const std::vector<HelpSection>& helpSections();

// The whole text, `program` being the name the user invoked (its last path component).
std::string helpText(const std::string& program);

}  // namespace dsc::cli
