#include "HelpText.h"

#include <filesystem>
#include <sstream>

#include "ParameterTable.h"
#include "SectionedHelp.h"

namespace dsc::cli {

namespace {

constexpr std::size_t kIndent = 28;

std::string optionLine(const ParameterSpec& p) {
  std::string head = "  --" + p.flag;
  if (p.kind != ParamKind::Boolean && !p.valueHint.empty()) head += " " + p.valueHint;
  std::string description = p.description;
  if (!p.defaultValue.empty() && p.kind != ParamKind::Boolean) description += " [" + p.defaultValue + "]";
  const std::string text = wrapText(description, kIndent, kIndent) + "\n";
  if (head.size() + 1 >= kIndent) return head + "\n" + std::string(kIndent, ' ') + text;
  return head + std::string(kIndent - head.size(), ' ') + text;
}

}  // namespace

const std::vector<HelpSection>& helpSections() {
  static const std::vector<HelpSection> sections = {
      {"Input", {"info", "series-uid", "spacing", "rescale", "window", "percentiles", "probability"}},
      {"Model",
       {"phases", "alpha", "blur", "init", "initial-labels", "sampling", "no-fairing", "max-iterations",
        "relabel-interval"}},
      {"Fibre orientation",
       {"orientation", "orientation-directions", "orientation-scales", "orientation-plane", "matrix-phase",
        "probability-output"}},
      {"Mesh", {"edge-length", "edge-voxels", "thin-layers", "threads", "memory-limit"}},
      {"Outputs", {"labelmap", "stats", "measurements", "preview", "export", "phase-names", "quiet"}},
      {"FEM pass", {"fem-quality", "fem-min-dihedral", "fem-radius-edge"}},
      {"3D Slicer (the module's command line)",
       {"probability-1", "probability-2", "probability-3", "probability-4", "probability-5", "probability-6",
        "slicer-progress", "returnparameterfile", "xml"}},
  };
  return sections;
}

std::string helpText(const std::string& program) {
  const std::string name = std::filesystem::path(program).filename().string();
  std::ostringstream os;
  os << "Usage: " << name << " INPUT OUTPUT.vtu [options]\n"
     << "       " << name << " INPUT --info [options]\n\n"
     << wrapText("Segments a CT or MRI volume (NRRD, NIfTI, MetaImage, TIFF or a DICOM directory) into phases and "
                "writes a labelled tetrahedral mesh of the whole image box in the input's physical LPS coordinates "
                "(mm): a piecewise-constant Mumford-Shah model evolved on a Deformable Simplicial Complex. Values "
                "follow an option after a space or '='; defaults in brackets.",
                0, 0)
     << "\n";
  for (const HelpSection& s : helpSections()) {
    os << "\n" << s.title << ":\n";
    for (const std::string& flag : s.flags)
      if (const ParameterSpec* p = findParameter(flag)) os << optionLine(*p);
  }
  os << "\nOther:\n"
     << "  --help                    this text\n"
     << "  --version                 the version\n"
     << "\nExamples:\n"
     << "  " << name << " ct.nrrd ct.vtu --phases 3 --labelmap ct_labels.nrrd --preview ct.png\n"
     << "  " << name << " dicom_dir/ bone.vtu --phases auto --export bone.msh,bone.inp --measurements bone.csv\n"
     << "  " << name << " ct.nii.gz --info --phases auto\n"
     << "  " << name << " composite.tif plies.vtu --orientation 4 --matrix-phase intensity --spacing 1,1,1\n";
  return os.str();
}

}  // namespace dsc::cli
