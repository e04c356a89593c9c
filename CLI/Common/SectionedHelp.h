// --help for a TCLAP command line as a user reads it: the program named as invoked, a
// synopsis, the options in named sections (in the order given) with their descriptions
// wrapped at 80 columns, and examples. TCLAP's own lists the options unordered under the
// program's full path.
#pragma once

#include <tclap/CmdLine.h>

#include <string>
#include <vector>

namespace dsc::cli {

// `text` wrapped at 80 columns, starting at `column`; every line after the first is
// indented by `indent`.
std::string wrapText(const std::string& text, std::size_t column, std::size_t indent);

struct HelpGroup {
  std::string title;
  std::vector<std::string> flags;  // long names without "--"
};

// "NAME version V" on stdout, the program named as invoked (not by its path).
void printVersion(TCLAP::CmdLineInterface& cmd);

class SectionedHelp : public TCLAP::StdOutput {
 public:
  // `synopsis` follows the program name ("IMAGE LABELS [options]"); each example line
  // follows it too.
  SectionedHelp(std::string synopsis, std::vector<HelpGroup> groups, std::vector<std::string> examples);
  void usage(TCLAP::CmdLineInterface& cmd) override;
  void version(TCLAP::CmdLineInterface& cmd) override { printVersion(cmd); }

 private:
  std::string synopsis_;
  std::vector<HelpGroup> groups_;
  std::vector<std::string> examples_;
};

}  // namespace dsc::cli
