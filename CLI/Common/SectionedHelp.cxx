#include "SectionedHelp.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace dsc::cli {

namespace {

constexpr std::size_t kWidth = 80, kIndent = 28;

}  // namespace

std::string wrapText(const std::string& text, std::size_t column, std::size_t indent) {
  std::istringstream words(text);
  std::string word, out;
  while (words >> word) {
    if (!out.empty() && column + 1 + word.size() > kWidth && column > indent) {
      out += "\n" + std::string(indent, ' ');
      column = indent;
    } else if (!out.empty()) {
      out += ' ';
      ++column;
    }
    out += word;
    column += word.size();
  }
  return out;
}

SectionedHelp::SectionedHelp(std::string synopsis, std::vector<HelpGroup> groups, std::vector<std::string> examples)
    : synopsis_(std::move(synopsis)), groups_(std::move(groups)), examples_(std::move(examples)) {}

void printVersion(TCLAP::CmdLineInterface& cmd) {
  std::cout << std::filesystem::path(cmd.getProgramName()).filename().string() << " version " << cmd.getVersion()
            << std::endl;
}

void SectionedHelp::usage(TCLAP::CmdLineInterface& cmd) {
  const std::string name = std::filesystem::path(cmd.getProgramName()).filename().string();
  std::ostream& os = std::cout;
  os << "Usage: " << name << " " << synopsis_ << "\n\n" << wrapText(cmd.getMessage(), 0, 0) << "\n";
  const auto print = [&](const TCLAP::Arg& a) {
    std::string head = "  " + a.longID();
    const std::size_t bracket = head.find(" <");  // "--size <n>" -> "--size n"
    if (bracket != std::string::npos && head.back() == '>')
      head = head.substr(0, bracket) + " " + head.substr(bracket + 2, head.size() - bracket - 3);
    if (head.size() + 1 >= kIndent) os << head << "\n" << std::string(kIndent, ' ');
    else os << head << std::string(kIndent - head.size(), ' ');
    os << wrapText(a.getDescription(), kIndent, kIndent) << "\n";
  };
  std::vector<std::string> listed = {"help", "version", "ignore_rest"};
  for (const HelpGroup& g : groups_) {
    os << "\n" << g.title << ":\n";
    for (const std::string& flag : g.flags)
      for (TCLAP::Arg* a : cmd.getArgList())
        if (a->getName() == flag) {
          print(*a);
          listed.push_back(flag);
        }
  }
  os << "\nOther:\n";
  for (TCLAP::Arg* a : cmd.getArgList())  // an option no group names is still shown
    if (std::find(listed.begin(), listed.end(), a->getName()) == listed.end()) print(*a);
  os << "  --help                    this text\n  --version                 the version\n";
  if (!examples_.empty()) {
    os << "\nExamples:\n";
    for (const std::string& e : examples_) os << "  " << name << " " << e << "\n";
  }
}

}  // namespace dsc::cli
