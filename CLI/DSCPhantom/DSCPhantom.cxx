// DSCPhantom IMAGE LABELS [options]: writes a synthetic multi-phase volume (float) and
// its ground-truth labels (uint8, label k = k-th darkest phase) with the same geometry.
#include <iostream>

#include <tclap/CmdLine.h>

#include "CommaList.h"
#include "SectionedHelp.h"
#include "ErrorReporting.h"
#include "Version.h"
#include "dsc/Error.h"
#include "dsc/io/ImageWriter.h"
#include "dsc/io/OutputPath.h"
#include "dsc/phantom/GeneratePhantom.h"

namespace {

struct PhantomCommandLine {
  dsc::PhantomParameters parameters;
  std::string imagePath;
  std::string labelPath;
  bool exitNow = false;
};

PhantomCommandLine parse(int argc, char** argv) {
  using dsc::cli::parseDoubles;
  PhantomCommandLine out;
  dsc::PhantomParameters& p = out.parameters;
  TCLAP::CmdLine cmd("Synthetic multi-phase phantom with known ground truth (balls, a torus, boxes, a thin slab, "
                     "a ball inside a box; touching shapes form junction lines).",
                     ' ', dsc::cli::kVersion);
  cmd.setExceptionHandling(false);
  TCLAP::UnlabeledValueArg<std::string> image("image", "Output image (float; .nrrd, .nii, .nii.gz, .mha)", true, "",
                                              "IMAGE", cmd);
  TCLAP::UnlabeledValueArg<std::string> labels("labels", "Output ground-truth labels (uint8)", true, "", "LABELS", cmd);
  TCLAP::ValueArg<std::string> layout("", "layout",
                                      "shapes (default): seven shapes meeting in junction lines, N phases; electrode: "
                                      "pores, particles and a thin bright network coating them (3 phases); laminate: "
                                      "plies of fibres at 0, 45, 90 and -45 degrees and resin (5 phases; intensities: "
                                      "resin, fibre); layers: tilted layers 1, 2, 3 and 1.5 voxels thick of phase 1 "
                                      "between slabs of phases 0 and 2 (3 phases)",
                                      false, "shapes", "shapes|electrode|laminate|layers", cmd);
  TCLAP::ValueArg<std::string> size("", "size", "Voxels: n or nx,ny,nz (default 100)", false, "100", "n|nx,ny,nz", cmd);
  TCLAP::ValueArg<int> phases("", "phases", "Number of phases N, 2..8 (default 3; the laminate: 5)", false, 3, "N", cmd);
  TCLAP::ValueArg<std::string> spacing("", "spacing", "Voxel spacing in mm (default 1,1,1)", false, "1,1,1", "sx,sy,sz", cmd);
  TCLAP::ValueArg<std::string> origin("", "origin", "LPS mm of voxel (0,0,0) (default 0,0,0)", false, "0,0,0", "x,y,z", cmd);
  TCLAP::ValueArg<std::string> direction("", "direction", "Orthonormal direction matrix, 9 values row by row", false,
                                         "1,0,0,0,1,0,0,0,1", "d11,...,d33", cmd);
  TCLAP::ValueArg<std::string> intensities("", "intensities", "N increasing phase intensities in [0,1] (default k/(N-1); the laminate: resin,fibre, default 0.3,0.7)",
                                           false, "", "i0,...", cmd);
  TCLAP::ValueArg<double> blur("", "blur",
                               "Gaussian point spread, standard deviation in mm (default 0; at most 64 voxel lengths)",
                               false, 0.0, "sigma", cmd);
  TCLAP::ValueArg<double> noise("", "noise-variance", "Variance of Gaussian noise, clipped to [0,1] (default 0)", false,
                                0.0, "var", cmd);
  TCLAP::ValueArg<unsigned long long> seed("", "seed", "Noise seed (default 1)", false, 1, "seed", cmd);
  TCLAP::ValueArg<int> supersampling("", "supersampling", "s^3 samples per voxel for intensities (default 1)", false, 1,
                                     "s", cmd);
  dsc::cli::SectionedHelp help(
      "IMAGE LABELS [options]",
      {{"Outputs", {"image", "labels"}},
       {"Content", {"layout", "phases", "intensities"}},
       {"Geometry", {"size", "spacing", "origin", "direction"}},
       {"Imaging", {"blur", "noise-variance", "seed", "supersampling"}}},
      {"phantom.nrrd truth.nrrd --size 64 --noise-variance 0.01 --blur 0.7",
       "ct.nii.gz truth.nii.gz --phases 4 --spacing 0.5,0.5,1.25 --origin -16,-16,0",
       "electrode.nrrd electrode_truth.nrrd --layout electrode --size 128 --noise-variance 0.03 --blur 0.4",
       "laminate.nrrd laminate_truth.nrrd --layout laminate --size 128 --noise-variance 0.01 --supersampling 2"});
  cmd.setOutput(&help);
  try {
    cmd.parse(argc, argv);
  } catch (const TCLAP::ExitException&) {
    out.exitNow = true;
    return out;
  } catch (const TCLAP::ArgException& e) {
    // TCLAP takes an unknown option for a missing positional argument: name the option.
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (arg.rfind("--", 0) != 0) continue;
      const std::string flag = arg.substr(0, arg.find('='));  // "--name" of "--name=value"
      bool known = false;
      for (const TCLAP::Arg* a : cmd.getArgList()) known = known || a->getName() == flag.substr(2);
      if (!known) throw dsc::ParameterError("unknown option " + flag + " (see --help)");
    }
    throw dsc::ParameterError(dsc::cli::commandLineError(e.error(), e.argId()));
  }
  out.imagePath = image.getValue();
  out.labelPath = labels.getValue();
  const auto n = dsc::cli::parseIntegers(size.getValue(), 0, "--size");
  if (n.size() != 1 && n.size() != 3) throw dsc::ParameterError("--size: give n or nx,ny,nz");
  for (int a = 0; a < 3; ++a) {
    const long long v = n.size() == 1 ? n[0] : n[static_cast<std::size_t>(a)];
    if (v < 8 || v > 4096) throw dsc::ParameterError("--size: 8..4096 voxels per axis");
    p.size[static_cast<std::size_t>(a)] = static_cast<int>(v);
  }
  if (layout.getValue() == "electrode") p.layout = dsc::PhantomLayout::Electrode;
  else if (layout.getValue() == "laminate") p.layout = dsc::PhantomLayout::Laminate;
  else if (layout.getValue() == "layers") p.layout = dsc::PhantomLayout::Layers;
  else if (layout.getValue() != "shapes") throw dsc::ParameterError("--layout: shapes, electrode, laminate or layers");
  p.phases = phases.isSet() || p.layout != dsc::PhantomLayout::Laminate ? phases.getValue() : 5;
  const auto s = parseDoubles(spacing.getValue(), 3, "--spacing");
  const auto o = parseDoubles(origin.getValue(), 3, "--origin");
  const auto d = parseDoubles(direction.getValue(), 9, "--direction");
  for (std::size_t a = 0; a < 3; ++a) {
    p.spacing[a] = s[a];
    p.origin[a] = o[a];
  }
  for (std::size_t a = 0; a < 9; ++a) p.direction[a] = d[a];
  if (intensities.isSet()) p.intensities = parseDoubles(intensities.getValue(), 0, "--intensities");
  p.blurSigma = blur.getValue();
  p.noiseVariance = noise.getValue();
  p.seed = seed.getValue();
  p.supersampling = supersampling.getValue();
  dsc::validate(p);
  return out;
}

int run(int argc, char** argv) {
  const PhantomCommandLine cl = parse(argc, argv);
  if (cl.exitNow) return 0;
  dsc::requireDistinctPaths({}, {{"IMAGE", cl.imagePath}, {"LABELS", cl.labelPath}});
  dsc::requireWritableOutput(cl.imagePath);
  dsc::requireWritableOutput(cl.labelPath);
  if (!dsc::isSupportedVolumeExtension(cl.imagePath) || !dsc::isSupportedVolumeExtension(cl.labelPath)) {
    throw dsc::OutputError((dsc::isSupportedVolumeExtension(cl.imagePath) ? cl.labelPath : cl.imagePath) +
                           ": unsupported output format (use .nrrd, .nii, .nii.gz or .mha)");
  }
  const dsc::PhantomVolumes v = dsc::generatePhantom(cl.parameters);
  dsc::writeVolume(v.image, cl.imagePath);
  dsc::writeVolume(v.labels, cl.labelPath);
  const auto& p = cl.parameters;
  std::cout << "DSCPhantom: wrote " << cl.imagePath << " and " << cl.labelPath << " ("
            << (p.layout == dsc::PhantomLayout::Electrode  ? "electrode, "
                : p.layout == dsc::PhantomLayout::Laminate ? "laminate, "
                : p.layout == dsc::PhantomLayout::Layers   ? "layers, "
                                                           : "") << p.size[0] << "x" << p.size[1]
            << "x" << p.size[2] << ", " << p.phases << " phases, blur " << p.blurSigma << " mm, noise variance "
            << p.noiseVariance << ", seed " << p.seed << ")" << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return dsc::cli::runGuarded("DSCPhantom", [&] { return run(argc, argv); });
}
