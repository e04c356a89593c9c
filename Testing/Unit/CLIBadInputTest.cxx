// The command-line programs on bad input: one error line naming the file, a non-zero
// exit, no crash and no output file. Plus the happy path of --info.
#include <sys/stat.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "BadInputFiles.h"
#include "SyntheticDicom.h"
#include "TestSupport.h"
#include "dsc/io/ImageWriter.h"

namespace {

using dsc::test::CommandResult;
using dsc::test::runCommand;

const std::string kSegmentation = dsc::test::binDir() + "/DSCSegmentation";
const std::string kPhantom = dsc::test::binDir() + "/DSCPhantom";

std::string quote(const std::string& s) { return "'" + s + "'"; }

class CLIBadInput : public ::testing::Test {
 protected:
  dsc::test::TempDir dir;
  dsc::test::TempDir outDir;
  std::string output = outDir.file("out.vtu");

  // Runs DSCSegmentation and checks the error contract.
  void expectError(const std::string& arguments, const std::string& fragment) {
    const CommandResult r = runCommand(quote(kSegmentation) + " " + arguments);
    EXPECT_NE(r.exitCode, 0) << arguments << "\n" << r.output;
    EXPECT_LT(r.exitCode, 128) << "crashed: " << arguments << "\n" << r.output;
    EXPECT_EQ(r.output.rfind("DSCSegmentation: error: ", 0), 0u) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "not one line: " << r.output;
    EXPECT_NE(r.output.find(fragment), std::string::npos) << "expected '" << fragment << "' in: " << r.output;
    EXPECT_EQ(dsc::test::fileCount(outDir.path()), 0u) << "output written for " << arguments;
  }
  // A 12^3 DSCPhantom volume in dir (its labels beside it), for runs that must start.
  std::string smallPhantom() {
    const std::string image = dir.file("v.nrrd");
    EXPECT_EQ(runCommand(quote(kPhantom) + " --size 12 " + quote(image) + " " + quote(dir.file("t.nrrd"))).exitCode, 0);
    return image;
  }
  void expectInputError(const std::string& input, const std::string& problem) {
    expectError(quote(input) + " " + quote(output) + " --info", input + ": ");
    expectError(quote(input) + " " + quote(output) + " --info", problem);
  }
};

}  // namespace

TEST_F(CLIBadInput, MissingPath) { expectInputError(dir.file("nothing.nrrd"), "no such file"); }

TEST_F(CLIBadInput, TextFile) { expectInputError(dsc::test::BadInputFiles(dir).textFile, "not an image"); }

TEST_F(CLIBadInput, TruncatedNrrd) { expectInputError(dsc::test::BadInputFiles(dir).truncatedNrrd, ""); }

TEST_F(CLIBadInput, TwoDimensionalImage) {
  const dsc::test::BadInputFiles bad(dir);
  expectInputError(bad.image2d, "2-D");
  expectInputError(bad.singleSlice, "2-D");
}

TEST_F(CLIBadInput, EmptyImage) { expectInputError(dsc::test::BadInputFiles(dir).emptyImage, ""); }

TEST_F(CLIBadInput, NaNAndInfiniteVoxels) {
  const dsc::test::BadInputFiles bad(dir);
  expectInputError(bad.nanImage, "NaN or infinite");
  expectInputError(bad.infImage, "NaN or infinite");
}

TEST_F(CLIBadInput, DirectoryWithoutDicom) {
  expectInputError(dsc::test::BadInputFiles(dir).noDicomDir, "no DICOM");
}

TEST_F(CLIBadInput, SeveralSeriesAndAnUnknownSeriesUid) {
  dsc::test::SyntheticSeries a, b;
  a.seriesUid = "1.2.826.0.1.3680043.2.1125.8.1";
  a.positions = dsc::test::stackPositions(4, 2.0);
  b.seriesUid = "1.2.826.0.1.3680043.2.1125.8.2";
  b.positions = dsc::test::stackPositions(3, 2.0);
  const std::string dicom = dir.file("dicom");
  dsc::test::writeSyntheticSeries(dicom, "a", a);
  dsc::test::writeSyntheticSeries(dicom, "b", b);
  expectError(quote(dicom) + " " + quote(output) + " --info --series-uid 9.9.9", dicom + ": no series with UID '9.9.9'");
  // The known UID works.
  const CommandResult r = runCommand(quote(kSegmentation) + " " + quote(dicom) + " " + quote(output) +
                                     " --info --series-uid " + b.seriesUid);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("series:     " + b.seriesUid), std::string::npos) << r.output;
  // A run without --series-uid says which series it took and how to choose another.
  const CommandResult run = runCommand(quote(kSegmentation) + " " + quote(dicom) + " " + quote(output));
  EXPECT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("note: 2 series in " + dicom + "; segmenting " + a.seriesUid + " (4 slices)"),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("--series-uid UID chooses another"), std::string::npos) << run.output;
  std::filesystem::remove(output);
}

TEST_F(CLIBadInput, PhasesOutOfRange) {
  const std::string image = dir.file("phantom.nrrd");
  ASSERT_EQ(runCommand(quote(kPhantom) + " --size 16 " + quote(image) + " " + quote(dir.file("labels.nrrd"))).exitCode, 0);
  expectError(quote(image) + " " + quote(output) + " --info --phases 1", "--phases");
  expectError(quote(image) + " " + quote(output) + " --info --phases 256", "--phases");
}

TEST_F(CLIBadInput, UnwritableOutput) {
  const std::string image = dir.file("phantom.nrrd");
  ASSERT_EQ(runCommand(quote(kPhantom) + " --size 16 " + quote(image) + " " + quote(dir.file("labels.nrrd"))).exitCode, 0);
  const std::string missing = outDir.file("no/such/dir/out.vtu");
  expectError(quote(image) + " " + quote(missing) + " --info", missing + ": directory");
  expectError(quote(image) + " " + quote(outDir.path().string()) + " --info", "is a directory");
  if (std::filesystem::exists("/proc/self")) {  // unwritable even for root
    expectError(quote(image) + " /proc/dscseg-out.vtu --info", "/proc/dscseg-out.vtu: directory '/proc' is not writable");
  }
}

TEST_F(CLIBadInput, UnknownOptionAndMissingArguments) {
  expectError(quote(dir.file("x.nrrd")) + " " + quote(output) + " --no-such-option", "--no-such-option");
  expectError("", "missing");
  expectError(quote(dir.file("x.nrrd")), "missing OUTPUT.vtu");
  expectError(quote(dir.file("x.nrrd")) + " " + quote(output) + " --quiet=yes", "--quiet=yes");
  expectError(quote(dir.file("x.nrrd")) + " " + quote(output) + " --thin-layers=1", "--thin-layers=1");
  expectError(quote(dir.file("x.nrrd")) + " " + quote(output) + " --rescale cubic", "cubic");
  expectError(quote(dir.file("x.nrrd")) + " " + quote(output) + " --window 5", "--window");
  // Without OUTPUT (--info), an unknown option must not pass for the mesh's name.
  expectError(quote(dir.file("x.nrrd")) + " --info --no-such-option", "unknown option --no-such-option");
  // Nor, alone, for the input's.
  expectError("--no-such-option", "unknown option --no-such-option");
  // DSCPhantom too names the option, not the argument it stood for.
  for (const std::string& arguments : {std::string("--no-such-option"), quote(dir.file("a.nrrd")) + " " +
                                                                            quote(dir.file("b.nrrd")) + " --sise 20"}) {
    const CommandResult r = runCommand(quote(kPhantom) + " " + arguments);
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_EQ(r.output.rfind("DSCPhantom: error: unknown option --", 0), 0u) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
  const CommandResult missing = runCommand(quote(kPhantom) + " " + quote(dir.file("a.nrrd")));
  EXPECT_EQ(missing.output, "DSCPhantom: error: missing labels (see --help)\n");
  EXPECT_EQ(dsc::test::fileCount(dir.path()), 0u);
}

TEST(CLI, VersionNamesTheProgram) {
  for (const char* program : {"DSCSegmentation", "DSCPhantom", "DSCBatch"}) {
    const CommandResult r = runCommand(quote(dsc::test::binDir() + "/" + program) + " --version");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(r.output.rfind(std::string(program) + " version ", 0), 0u) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
}

TEST_F(CLIBadInput, OrientationOptionsOutOfRange) {
  const std::string run = quote(dir.file("x.nrrd")) + " " + quote(output) + " ";
  expectError(run + "--orientation 10", "--orientation: K must be 1..9");
  expectError(run + "--orientation -1", "--orientation");
  expectError(run + "--orientation 2 --orientation-directions 0,90", "exclude each other");
  expectError(run + "--orientation 2 --matrix-phase resin", "resin");
  expectError(run + "--orientation 2 --orientation-scales 0,4", "--orientation-scales");
  expectError(run + "--orientation 2 --orientation-scales 1", "--orientation-scales");
  expectError(run + "--orientation 2 --orientation-scales 1,3,-1", "the averaging scale must be a length");
  expectError(run + "--orientation 2 --orientation-scales 1,3,4,5", "sigma,rho or sigma,rho,averaging");
  expectError(run + "--orientation 2 --orientation-plane 5", "give along,across in mm, or 0");
  expectError(run + "--orientation 2 --orientation-plane 2,3", "0 < across <= along");
  expectError(run + "--orientation 2 --orientation-plane 4,0", "0 < across <= along");
  expectError(run + "--orientation 2 --orientation-plane 4,x", "--orientation-plane");
  expectError(run + "--orientation 2 --orientation-plane 2e4,2", "along < 10^4");
  expectError(run + "--orientation-plane 12,2", "need --orientation K");
  expectError(run + "--orientation-directions 0,0.5", "less than 1 degree apart");
  expectError(run + "--orientation-directions 1:0", "neither an angle");
  expectError(run + "--orientation-directions 0:0:0,90", "zero");
  expectError(run + "--orientation-directions abc", "neither an angle");
  expectError(run + "--matrix-phase intensity", "need --orientation");
  expectError(run + "--probability-output " + quote(outDir.file("p")), "need --orientation");
  expectError(run + "--orientation 2 --matrix-phase intensity --phases 2", "give 3 phases");
  expectError(run + "--orientation 2 --probability " + quote(dir.file("a.nrrd")) + "," + quote(dir.file("b.nrrd")),
              "excludes it");
  // Plies of four directions, nine asked for: the run says so and writes nothing.
  const std::string image = dir.file("laminate.nrrd");
  ASSERT_EQ(runCommand(quote(kPhantom) + " --layout laminate --size 32 --noise-variance 0.01 " + quote(image) + " " +
                       quote(dir.file("t.nrrd"))).exitCode,
            0);
  expectError(quote(image) + " " + quote(output) + " --orientation 9 --probability-output " + quote(outDir.file("p")),
              "distinct fibre directions, not the 9 asked for");
  expectError(quote(image) + " " + quote(output) + " --orientation 4 --memory-limit 20", "more than the");
  // Scales far wider than the image's voxels are refused before any work (they would
  // run for hours on a large volume), in mm of this image.
  expectError(quote(image) + " " + quote(output) + " --orientation 4 --orientation-scales 1,9000",
              "rho (9000 mm) is wider than 64 voxel lengths (64 mm on this image)");
  expectError(quote(image) + " " + quote(output) + " --orientation 4 --spacing 0.01,0.01,0.01 --orientation-plane 1,0.5",
              "the plane's along scale (1 mm) is wider than 64 voxel lengths (0.64 mm on this image)");
}

TEST_F(CLIBadInput, InitialLabelsThatAreNotALabelling) {
  const std::string image = smallPhantom();
  const std::string run = quote(image) + " " + quote(output) + " --initial-labels ";
  expectError(run + quote(dir.file("none.nrrd")), "none.nrrd: no such file");
  expectError(run + quote(image), "is not a label (whole numbers 0..255)");
  expectError(run + quote(dir.file("t.nrrd")) + " --phases 4",
              "t.nrrd: the initial labels hold 3 labels, not the 4 phases asked for");
  expectError(run + quote(dir.file("t.nrrd")) + " --init otsu", "--initial-labels replaces --init's thresholds");
  expectError(run + quote(dir.file("t.nrrd")) + " --probability " + quote(image) + "," + quote(image),
              "for the intensity model, not with --probability or --orientation");
  expectError(run + "''", "--initial-labels: give a label map");
  const std::string sizes = "dimension: 3\nsizes: 12 12 12";
  std::vector<float> gap(12 * 12 * 12, 0.0f);
  for (std::size_t v = 0; v < gap.size(); v += 3) gap[v] = 2.0f;
  dsc::test::writeBytes(dir.file("gap.nrrd"), dsc::test::nrrd(sizes, dsc::test::rawFloats(gap)));
  expectError(run + quote(dir.file("gap.nrrd")), "gap.nrrd: the initial labels hold label 2 but no voxel of label 1");
  dsc::test::writeBytes(dir.file("one.nrrd"),
                        dsc::test::nrrd(sizes, dsc::test::rawFloats(std::vector<float>(gap.size(), 0.0f))));
  expectError(run + quote(dir.file("one.nrrd")), "one.nrrd: the initial labels hold one label only");
  dsc::test::writeBytes(dir.file("other.nrrd"), dsc::test::nrrd("dimension: 3\nsizes: 12 12 11",
                                                     dsc::test::rawFloats(std::vector<float>(12 * 12 * 11, 0.0f))));
  expectError(run + quote(dir.file("other.nrrd")), "do not lie on the input's grid");
  expectError(run + quote(dir.file("t.nrrd")) + " --labelmap " + quote(dir.file("t.nrrd")), "--initial-labels");
}

TEST_F(CLIBadInput, PhantomProgramRefusesBadParameters) {
  const CommandResult r = runCommand(quote(kPhantom) + " --phases 9 " + quote(outDir.file("i.nrrd")) + " " +
                                     quote(outDir.file("l.nrrd")));
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_EQ(r.output.rfind("DSCPhantom: error: ", 0), 0u) << r.output;
  EXPECT_EQ(dsc::test::fileCount(outDir.path()), 0u);
  const CommandResult wide = runCommand(quote(kPhantom) + " --size 16 --blur 100 " + quote(outDir.file("i.nrrd")) +
                                        " " + quote(outDir.file("l.nrrd")));
  EXPECT_EQ(wide.exitCode, 2) << wide.output;
  EXPECT_NE(wide.output.find("at most 64 voxel lengths"), std::string::npos) << wide.output;
  EXPECT_EQ(dsc::test::fileCount(outDir.path()), 0u);
  for (const char* layout : {"--layout layers --phases 4", "--layout layer"}) {
    const CommandResult bad = runCommand(quote(kPhantom) + " " + layout + " " + quote(outDir.file("i.nrrd")) + " " +
                                         quote(outDir.file("l.nrrd")));
    EXPECT_EQ(bad.exitCode, 2) << bad.output;
    EXPECT_EQ(bad.output.rfind("DSCPhantom: error: ", 0), 0u) << bad.output;
    EXPECT_EQ(std::count(bad.output.begin(), bad.output.end(), '\n'), 1) << bad.output;
    EXPECT_EQ(dsc::test::fileCount(outDir.path()), 0u);
  }
}

// --help as a user reads it: the program as invoked, the options in groups, examples.
TEST(CLI, HelpIsGroupedAndNamesTheProgram) {
  const CommandResult phantom = runCommand(quote(kPhantom) + " --help");
  EXPECT_EQ(phantom.exitCode, 0) << phantom.output;
  EXPECT_EQ(phantom.output.rfind("Usage: DSCPhantom IMAGE LABELS [options]", 0), 0u) << phantom.output;
  std::size_t last = 0;
  for (const char* part : {"\nContent:", "--phases N", "\nGeometry:", "--size", "\nImaging:", "--noise-variance",
                           "\nExamples:\n  DSCPhantom "}) {
    const std::size_t at = phantom.output.find(part);
    EXPECT_NE(at, std::string::npos) << part;
    EXPECT_GT(at, last) << part;
    last = at;
  }
  const CommandResult segmentation = runCommand(quote(kSegmentation) + " --help");
  EXPECT_EQ(segmentation.exitCode, 0) << segmentation.output;
  EXPECT_EQ(segmentation.output.rfind("Usage: DSCSegmentation INPUT OUTPUT.vtu [options]", 0), 0u);
  EXPECT_NE(segmentation.output.find("\nFEM pass:\n  --fem-quality"), std::string::npos) << segmentation.output;
}

TEST(CLI, InfoDescribesAPhantomAndWritesNothing) {
  dsc::test::TempDir dir;
  const std::string image = dir.file("phantom.nrrd");
  const CommandResult made = runCommand(quote(kPhantom) + " --size 40,36,30 --spacing 1,1,2 --phases 4 " + quote(image) +
                                        " " + quote(dir.file("labels.nrrd")));
  ASSERT_EQ(made.exitCode, 0) << made.output;
  const CommandResult info = runCommand(quote(kSegmentation) + " " + quote(image) + " " + quote(dir.file("out.vtu")) +
                                        " --info --phases 4 --rescale percentile --percentiles 1,99");
  EXPECT_EQ(info.exitCode, 0) << info.output;
  EXPECT_NE(info.output.find("size:       40 x 36 x 30"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("spacing:    1 1 2 mm"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("otsu:"), std::string::npos) << info.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out.vtu")));
  // Without OUTPUT, and with the values after '=' (the spelling of GNU tools).
  const CommandResult alone = runCommand(quote(kSegmentation) + " " + quote(image) +
                                         " --info --phases=4 --rescale=percentile --percentiles=1,99");
  EXPECT_EQ(alone.exitCode, 0) << alone.output;
  EXPECT_EQ(alone.output, info.output);
}

TEST_F(CLIBadInput, SegmentationOptionsOutOfRange) {
  const std::string in = quote(dir.file("x.nrrd")) + " " + quote(output);
  expectError(in + " --alpha -1", "--alpha");
  expectError(in + " --blur -1", "--blur");
  expectError(in + " --blur nan", "--blur");
  expectError(in + " --blur 0.5 --orientation 2", "--blur is for the intensity model");
  expectError(in + " --edge-length 0", "--edge-length");
  expectError(in + " --max-iterations -5", "--max-iterations");
  expectError(in + " --threads -1", "--threads");
  expectError(in + " --threads 100000", "--threads");
  expectError(in + " --init kmeans", "--init");
  expectError(in + " --sampling cubic", "--sampling");
  expectError(in + " --edge-voxels 0.2", "--edge-voxels");
  expectError(in + " --probability only.nrrd", "--probability");
  expectError(in + " --phase-names a,b", "--phase-names");
  expectError(in + " --export out.xyz", "out.xyz");
  expectError(quote(dir.file("x.nrrd")) + " " + quote(outDir.file("mesh.abc")), "mesh.abc");
}

// A header naming its data elsewhere: only regular files inside the header's directory
// are read; devices, FIFOs and paths outside are refused with one line.
TEST_F(CLIBadInput, DetachedDataOutsideTheHeadersDirectoryIsRefused) {
  auto header = [&](const std::string& name, const std::string& dataLine) {
    const std::string path = dir.file(name);
    std::ofstream(path) << (name.find(".mhd") != std::string::npos
                                ? "ObjectType = Image\nNDims = 3\nDimSize = 4 4 4\nElementType = MET_UCHAR\n" + dataLine + "\n"
                                : "NRRD0004\ntype: unsigned char\ndimension: 3\nsizes: 4 4 4\nencoding: raw\n" + dataLine + "\n");
    return path;
  };
  expectInputError(header("abs.nhdr", "data file: /etc/passwd"), "outside the header's directory");
  expectInputError(header("up.nhdr", "data file: ../../../../etc/passwd"), "outside the header's directory");
  expectInputError(header("dev.nhdr", "data file: /dev/urandom"), "outside the header's directory");
  expectInputError(header("meta.mhd", "ElementDataFile = /etc/passwd"), "outside the header's directory");
  expectInputError(header("list.nhdr", "data file: LIST\n/etc/passwd"), "outside the header's directory");
  expectInputError(header("missing.nhdr", "data file: none.raw"), "does not exist");
  const std::string fifo = dir.file("pipe.raw");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expectInputError(header("fifo.nhdr", "data file: pipe.raw"), "not a regular file");
  expectInputError(fifo, "not a regular file");
  // Beside the header, the data is read.
  std::string bytes(64, '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i);
  std::ofstream(dir.file("ok.raw"), std::ios::binary) << bytes;
  const CommandResult ok = runCommand(quote(kSegmentation) + " " + quote(header("ok.nhdr", "data file: ok.raw")) + " " +
                                      quote(output) + " --info");
  EXPECT_EQ(ok.exitCode, 0) << ok.output;
}

// A series with one slice cut short, anywhere from the file meta information to the pixel
// data: one line naming the file, never GDCM's abort, never a volume with a garbage slice.
TEST_F(CLIBadInput, TruncatedDicomSliceIsRefused) {
  dsc::test::SyntheticSeries s;
  s.seriesUid = "1.2.826.0.1.3680043.2.1125.8.9";
  s.columns = 64;
  s.rows = 64;
  s.positions = dsc::test::stackPositions(4, 2.0);
  const std::string clean = dir.file("clean");
  dsc::test::writeSyntheticSeries(clean, "s", s);
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(clean)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_EQ(files.size(), 4u);
  const auto size = std::filesystem::file_size(files[1]);
  // Just past the preamble, inside the meta group, inside the data set, inside the pixels.
  for (const std::uintmax_t cut : {std::uintmax_t{132}, std::uintmax_t{160}, std::uintmax_t{600}, size - 100}) {
    const std::string cutDir = dir.file("cut" + std::to_string(cut));
    std::filesystem::create_directories(cutDir);
    for (const auto& f : files) std::filesystem::copy_file(f, cutDir + "/" + f.filename().string());
    std::filesystem::resize_file(cutDir + "/" + files[1].filename().string(), cut);
    expectError(quote(cutDir) + " " + quote(output) + " --info", files[1].filename().string() + ": truncated");
  }
  const CommandResult ok = runCommand(quote(kSegmentation) + " " + quote(clean) + " " + quote(output) + " --info");
  EXPECT_EQ(ok.exitCode, 0) << ok.output;
}

// No run replaces its input or one of its own outputs: refused before any work, the
// input untouched.
TEST_F(CLIBadInput, OutputsThatWouldReplaceTheInputOrEachOtherAreRefused) {
  const std::string image = smallPhantom();
  const auto before = std::filesystem::file_size(image);
  const std::string out = quote(output);
  expectError(quote(image) + " " + out + " --labelmap " + quote(image), "would replace the input");
  expectError(quote(image) + " " + out + " --stats " + quote(dir.file("./v.nrrd")), "would replace the input");
  expectError(quote(image) + " " + out + " --measurements " + quote(dir.file("sub/../v.nrrd")), "would replace the input");
  expectError(quote(image) + " " + out + " --stats " + out, "name the same file");
  expectError(quote(image) + " " + out + " --labelmap " + quote(outDir.file("x.nrrd")) + " --stats " +
                  quote(outDir.file("x.nrrd")),
              "name the same file");
  expectError(quote(image) + " " + out + " --probability " + quote(image) + "," + quote(output), "would replace the input");
  ASSERT_EQ(::link(image.c_str(), dir.file("hard.nrrd").c_str()), 0);
  expectError(quote(image) + " " + out + " --labelmap " + quote(dir.file("hard.nrrd")), "would replace the input");
  EXPECT_EQ(std::filesystem::file_size(image), before);
  const CommandResult p = runCommand(quote(kPhantom) + " " + quote(dir.file("same.nrrd")) + " " + quote(dir.file("same.nrrd")));
  EXPECT_NE(p.exitCode, 0);
  EXPECT_NE(p.output.find("name the same file"), std::string::npos) << p.output;
}

// NIfTI and MetaImage files cut short: refused, not read with whatever memory held.
TEST_F(CLIBadInput, TruncatedNiftiAndMetaImageAreRefused) {
  for (const std::string name : {"v.nii", "v.nii.gz", "v.mha"}) {
    const std::string image = dir.file(name);
    ASSERT_EQ(runCommand(quote(kPhantom) + " --size 20 --noise-variance 0.01 " + quote(image) + " " +
                         quote(dir.file("t_" + name)))
                  .exitCode,
              0);
    const auto size = std::filesystem::file_size(image);
    for (const double share : {0.3, 0.7, 0.99}) {
      const std::string cut = dir.file("cut" + std::to_string(static_cast<int>(share * 100)) + "_" + name);
      std::filesystem::copy_file(image, cut);
      std::filesystem::resize_file(cut, static_cast<std::uintmax_t>(static_cast<double>(size) * share));
      expectError(quote(cut) + " " + quote(output) + " --info", "truncated");
    }
  }
  // An uncompressed MetaImage with its data beside it, the data file cut short.
  const std::string raw = dir.file("d.raw");
  std::ofstream(dir.file("d.mhd")) << "ObjectType = Image\nNDims = 3\nDimSize = 8 8 8\nElementType = MET_UCHAR\n"
                                      "ElementDataFile = d.raw\n";
  std::ofstream(raw, std::ios::binary) << std::string(300, '\x01');
  expectError(quote(dir.file("d.mhd")) + " " + quote(output) + " --info", "truncated: 300 bytes");
}

// An output that cannot be written after others were: the run fails and leaves none of
// them, sidecar files included.
TEST_F(CLIBadInput, AFailedOutputRemovesTheOthers) {
  const std::string image = smallPhantom();
  // The exports' sidecars (one .stl per phase, the .xdmf's .h5, the .node's .ele) go too.
  const CommandResult r = runCommand(quote(kSegmentation) + " " + quote(image) + " " + quote(output) + " --labelmap " +
                                     quote(outDir.file("l.nrrd")) + " --export " + quote(outDir.file("s.stl")) + "," +
                                     quote(outDir.file("x.xdmf")) + "," + quote(outDir.file("t.node")) +
                                     " --stats /dev/full --quiet");
  EXPECT_NE(r.exitCode, 0) << r.output;
  EXPECT_LT(r.exitCode, 128) << r.output;
  EXPECT_EQ(dsc::test::fileCount(outDir.path()), 0u) << r.output;
}

namespace {
std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
}  // namespace

// A failed run leaves the files an earlier run wrote at the same paths as they were: the
// outputs are all staged, and replace the old ones only together.
TEST_F(CLIBadInput, AFailedRunLeavesEarlierOutputsAsTheyWere) {
  const std::string image = dir.file("v.nrrd"), other = dir.file("w.nrrd");
  ASSERT_EQ(runCommand(quote(kPhantom) + " --size 12 " + quote(image) + " " + quote(dir.file("t.nrrd"))).exitCode, 0);
  ASSERT_EQ(runCommand(quote(kPhantom) + " --size 12 --noise-variance 0.02 --seed 3 " + quote(other) + " " +
                       quote(dir.file("u.nrrd")))
                .exitCode,
            0);
  const std::string labels = outDir.file("l.nrrd"), stats = outDir.file("s.json");
  const std::string outputs = quote(output) + " --labelmap " + quote(labels) + " --quiet";
  ASSERT_EQ(runCommand(quote(kSegmentation) + " " + quote(image) + " " + outputs + " --stats " + quote(stats)).exitCode, 0);
  const std::string mesh = fileText(output), map = fileText(labels), json = fileText(stats);
  const std::size_t files = dsc::test::fileCount(outDir.path());
  // The second run's stats cannot be written after its mesh and label map were.
  const CommandResult r = runCommand(quote(kSegmentation) + " " + quote(other) + " " + outputs + " --stats /dev/full");
  EXPECT_NE(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("disk is full"), std::string::npos) << r.output;
  EXPECT_EQ(fileText(output), mesh);
  EXPECT_EQ(fileText(labels), map);
  EXPECT_EQ(fileText(stats), json);
  EXPECT_EQ(dsc::test::fileCount(outDir.path()), files) << "a temporary file stayed";
}

// An existing output keeps its permission bits when replaced; one its owner made
// read-only is refused before the run.
TEST_F(CLIBadInput, ExistingOutputsKeepTheirModeAndReadOnlyOnesAreRefused) {
  const std::string image = smallPhantom();
  std::ofstream(output) << "old";
  ASSERT_EQ(::chmod(output.c_str(), 0640), 0);
  ASSERT_EQ(runCommand(quote(kSegmentation) + " " + quote(image) + " " + quote(output) + " --quiet").exitCode, 0);
  struct stat st {};
  ASSERT_EQ(::stat(output.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  EXPECT_NE(fileText(output), "old");
  ASSERT_EQ(::chmod(output.c_str(), 0444), 0);
  const std::string before = fileText(output);
  const CommandResult r = runCommand(quote(kSegmentation) + " " + quote(image) + " " + quote(output) + " --quiet");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("read-only"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_EQ(fileText(output), before);
  ::chmod(output.c_str(), 0644);
}

// --quiet silences the Slicer progress that a return-parameter file otherwise implies.
TEST_F(CLIBadInput, QuietWinsOverTheReturnParameterFilesProgress) {
  const std::string image = smallPhantom();
  const CommandResult r = runCommand(quote(kSegmentation) + " " + quote(image) + " " + quote(output) +
                                     " --quiet --returnparameterfile " + quote(outDir.file("r.txt")));
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output.find("<filter-"), std::string::npos) << r.output;  // warnings still show
  EXPECT_NE(fileText(outDir.file("r.txt")).find("iterations = "), std::string::npos);
}

// A legal name too long once the temporary suffix is added fails before the computation.
TEST_F(CLIBadInput, ANameTooLongForTheTemporaryFileFailsFirst) {
  const std::string image = smallPhantom();
  const std::string name = std::string(245, 'n') + ".vtu";  // 249 characters: legal alone
  expectError(quote(image) + " " + quote(outDir.file(name)), "too long");
}

namespace {

// A little-endian classic TIFF of 8x8 pages, uncompressed, one strip each: bits and
// sample format per page.
void writeTiff(const std::string& path, const std::vector<std::pair<int, int>>& pages) {
  std::string f = "II";
  auto put = [&](std::uint64_t v, int bytes) {
    for (int b = 0; b < bytes; ++b) f.push_back(static_cast<char>((v >> (8 * b)) & 0xFF));
  };
  put(42, 2);
  put(8, 4);  // the first directory right after the header
  for (std::size_t p = 0; p < pages.size(); ++p) {
    const int bits = pages[p].first, format = pages[p].second;
    const std::uint64_t ifd = f.size(), entries = 9;
    const std::uint64_t data = ifd + 2 + entries * 12 + 4, bytes = 64u * static_cast<std::uint64_t>(bits / 8);
    put(entries, 2);
    auto entry = [&](int tag, int type, std::uint64_t value) {
      put(static_cast<std::uint64_t>(tag), 2);
      put(static_cast<std::uint64_t>(type), 2);
      put(1, 4);
      put(value, 4);
    };
    entry(256, 3, 8);                                   // width
    entry(257, 3, 8);                                   // height
    entry(258, 3, static_cast<std::uint64_t>(bits));    // bits per sample
    entry(259, 3, 1);                                   // no compression
    entry(262, 3, 1);                                   // black is zero
    entry(273, 4, data);                                // strip offset
    entry(277, 3, 1);                                   // samples per pixel
    entry(279, 4, bytes);                               // strip bytes
    entry(339, 3, static_cast<std::uint64_t>(format));  // sample format
    put(p + 1 < pages.size() ? data + bytes : 0, 4);    // the next directory
    for (std::uint64_t b = 0; b < bytes; ++b) f.push_back(static_cast<char>(b * 7 + p));
  }
  std::ofstream(path, std::ios::binary) << f;
}

}  // namespace

// A multi-page TIFF whose pages differ (a float page among 8-bit ones), or whose page
// chain runs past the end: refused, not read as garbage.
TEST_F(CLIBadInput, MixedOrTruncatedTiffPagesAreRefused) {
  const std::string mixed = dir.file("mixed.tif"), same = dir.file("same.tif");
  writeTiff(mixed, {{8, 1}, {8, 1}, {32, 3}, {8, 1}});
  expectInputError(mixed, "page 2 is 8x8, 32-bit float where page 0 is 8x8, 8-bit unsigned");
  writeTiff(same, {{8, 1}, {8, 1}, {8, 1}, {8, 1}});
  const CommandResult ok = runCommand(quote(kSegmentation) + " " + quote(same) + " " + quote(output) + " --info");
  EXPECT_EQ(ok.exitCode, 0) << ok.output;
  const std::string cut = dir.file("cut.tif");
  std::filesystem::copy_file(same, cut);
  std::filesystem::resize_file(cut, std::filesystem::file_size(same) - 100);
  expectInputError(cut, "truncated");
  // A page chain that points back to its first page: refused before ITK's libtiff
  // follows it (for ever).
  const std::string looping = dir.file("loop.tif");
  writeTiff(looping, {{8, 1}, {8, 1}});
  {
    std::fstream f(looping, std::ios::binary | std::ios::in | std::ios::out);
    f.seekp(8 + 2 + 9 * 12 + 4 + 64 + 2 + 9 * 12);  // page 1's pointer to the next page
    f.write("\x08\0\0\0", 4);
  }
  expectInputError(looping, "repeats an earlier directory");
}

// Absurd geometry and options: one line each, no crash, no ITK decoration in the message.
TEST_F(CLIBadInput, AbsurdSpacingsWindowsAndEdgesAreRefusedCleanly) {
  const std::string image = smallPhantom();
  const std::string run = quote(image) + " " + quote(output) + " --quiet ";  // no progress lines
  expectError(run + "--spacing 1e-300,1,1", "voxel spacing must lie in");  // crashed
  expectError(run + "--spacing 1e300,1,1", "voxel spacing must lie in");
  expectError(run + "--spacing 0.001,1,1000", "resample the volume first");
  expectError(run + "--edge-length 1e-9", "edge length too small");
  expectError(run + "--edge-length 1e9", "(0, 1e6] mm");
  expectError(run + "--phases ''", "--phases");
  expectError(run + "--window 5,6", "leaves no voxel inside");
  for (const std::string& args : {run + "--edge-length 1e-9", run + "--spacing 1e300,1,1"}) {
    const CommandResult r = runCommand(quote(kSegmentation) + " " + args);
    EXPECT_EQ(r.output.find("ITK ERROR"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find(".hxx"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("0x"), std::string::npos) << r.output;
  }
}

// Probability maps: a slot left out in the Slicer form, maps that are zero everywhere.
TEST_F(CLIBadInput, ProbabilityMapsWithAGapOrNoMassAreRefused) {
  dsc::FloatVolume zero;
  zero.geometry.size = {8, 8, 8};
  zero.voxels.assign(512, 0.0f);
  dsc::FloatVolume ramp = zero;
  for (std::size_t i = 0; i < 512; ++i) ramp.voxels[i] = static_cast<float>(i) / 511.0f;
  const std::string image = dir.file("img.nrrd"), z = dir.file("z.nrrd");
  dsc::writeVolume(ramp, image);
  dsc::writeVolume(zero, z);
  expectError(quote(image) + " " + quote(output) + " --probability-1 " + quote(image) + " --probability-3 " + quote(image),
              "--probability-3 given without --probability-2");
  expectError(quote(image) + " " + quote(output) + " --quiet --probability " + quote(z) + "," + quote(z),
              "zero everywhere");
}

// A blur wider than the library takes, known only with the image's spacing.
TEST_F(CLIBadInput, ABlurWiderThanSixtyFourVoxelsIsRefused) {
  const std::string image = smallPhantom();
  expectError(quote(image) + " " + quote(output) + " --quiet --blur 100", "blur sigma must be at most 64 voxel lengths");
}

// A header whose direction matrix shears or scales: refused (the mesh would be distorted).
TEST_F(CLIBadInput, NonOrthonormalDirectionIsRefused) {
  const std::string path = dir.file("shear.nrrd");
  std::string bytes(64, '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i);
  std::ofstream(path, std::ios::binary) << "NRRD0004\ntype: unsigned char\ndimension: 3\nspace: left-posterior-superior\n"
                                           "sizes: 4 4 4\nspace directions: (1,0,0) (0.5,1,0) (0,0,1)\nencoding: raw\n\n"
                                        << bytes;
  expectInputError(path, "not orthonormal");
}

// Headers whose geometry ITK refuses only while reading the voxels: a direction matrix
// with two equal columns, and an axis so short that its spacing is 0. The message names
// the header's fault, not a corrupt file, in MetaImage as in NRRD.
TEST_F(CLIBadInput, SingularGeometryIsNamedFromTheHeader) {
  std::string bytes(64, '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i);
  auto write = [&](const std::string& name, const std::string& header) {
    const std::string path = dir.file(name);
    std::ofstream(path, std::ios::binary) << header << bytes;
    return path;
  };
  const std::string nrrd = "NRRD0004\ntype: unsigned char\ndimension: 3\nspace: left-posterior-superior\nsizes: 4 4 4\n";
  expectInputError(write("singular.nrrd", nrrd + "space directions: (1,0,0) (0,1,0) (1,0,0)\nencoding: raw\n\n"),
                   "the direction matrix is not orthonormal");
  expectInputError(write("flat.nrrd", nrrd + "space directions: (1e-300,0,0) (0,1,0) (0,0,1)\nencoding: raw\n\n"),
                   "the header gives axis 0 a voxel spacing of 0; it must be positive");
  expectInputError(write("singular.mha", "ObjectType = Image\nNDims = 3\nDimSize = 4 4 4\n"
                                         "TransformMatrix = 1 0 0 0 1 0 1 0 0\nElementType = MET_UCHAR\n"
                                         "ElementDataFile = LOCAL\n"),
                   "the direction matrix is not orthonormal");
  // The caller's spacing replaces the header's: the direction is still checked.
  expectError(quote(write("sheared.nrrd", nrrd + "space directions: (1,0,0) (0,1,0) (1,0,0)\nencoding: raw\n\n")) +
                  " " + quote(output) + " --info --spacing 1,1,1",
              "the direction matrix is not orthonormal");
}

// Inputs whose trouble could pass for something else: the message names the real one.
TEST_F(CLIBadInput, OddInputsAreNamedForWhatTheyAre) {
  const std::string bilevel = dir.file("b1.tif");
  writeTiff(bilevel, {{1, 1}, {1, 1}, {1, 1}});
  expectInputError(bilevel, "1-bit samples");
  const std::string voxel = dir.file("one.nrrd");
  std::ofstream(voxel, std::ios::binary) << dsc::test::nrrd("dimension: 3\nsizes: 1 1 1", dsc::test::rawFloats({1.0f}));
  expectInputError(voxel, "a single voxel");
  // A double beyond the float range the model computes in.
  std::string ramp(8 * 8 * 8 * 8, '\0'), doubles = ramp;
  for (std::size_t i = 0; i < 512; ++i) {
    const double v = static_cast<double>(i % 64), w = i == 7 ? 1e300 : v;
    std::memcpy(&ramp[8 * i], &v, 8);
    std::memcpy(&doubles[8 * i], &w, 8);
  }
  const std::string big = dir.file("big.nrrd");
  std::ofstream(big, std::ios::binary) << "NRRD0004\ntype: double\ndimension: 3\nsizes: 8 8 8\nendian: little\n"
                                          "encoding: raw\n\n"
                                       << doubles;
  expectInputError(big, "beyond the single-precision range");
  // An origin so far out that the mesh could not be oriented: refused before the run.
  const std::string far = dir.file("far.nrrd");
  std::ofstream(far, std::ios::binary) << "NRRD0004\ntype: double\ndimension: 3\nsizes: 8 8 8\nendian: little\n"
                                          "space: left-posterior-superior\nspace origin: (1e300,0,0)\n"
                                          "space directions: (1,0,0) (0,1,0) (0,0,1)\nencoding: raw\n\n"
                                       << ramp;
  expectError(quote(far) + " " + quote(output) + " --quiet", "lies too far out");
}

// A broken NIfTI header: one line that quotes niftilib's reason, none of its own output.
TEST_F(CLIBadInput, ReaderLibrariesPrintNothingOfTheirOwn) {
  const std::string image = dir.file("v.nii");
  ASSERT_EQ(runCommand(quote(kPhantom) + " --size 12 " + quote(image) + " " + quote(dir.file("t.nii"))).exitCode, 0);
  std::string header = fileText(image);
  header[40] = 9;  // dim[0]: more than 7 dimensions
  header[41] = 0;
  const std::string bad = dir.file("bad.nii");
  std::ofstream(bad, std::ios::binary) << header;
  expectInputError(bad, "bad dim[0]");
  const CommandResult r = runCommand(quote(kSegmentation) + " " + quote(bad) + " " + quote(output) + " --info");
  EXPECT_EQ(r.output.find("** ERROR"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("(0x"), std::string::npos) << r.output;
}

// A run that would outgrow the memory limit is refused at once, with its estimate:
// before the smoothed copies of the image are made, or before the lattice is built; so
// is an absurd limit.
TEST_F(CLIBadInput, AMeshBeyondTheMemoryLimitIsRefusedAtOnce) {
  const std::string image = dir.file("v.nrrd");
  ASSERT_EQ(runCommand(quote(kPhantom) + " --size 40 " + quote(image) + " " + quote(dir.file("t.nrrd"))).exitCode, 0);
  const std::string run = quote(image) + " " + quote(output) + " --quiet ";
  expectError(run + "--memory-limit 60", "the smoothed start would need about");
  expectError(run + "--edge-length 0.5 --memory-limit 110", "the initial lattice would need about");
  expectError(run + "--memory-limit -1", "--memory-limit");
  const CommandResult ok = runCommand(quote(kSegmentation) + " " + run + "--memory-limit 4000");
  EXPECT_EQ(ok.exitCode, 0) << ok.output;
}

// A NRRD whose header runs into its data (no blank line) or names an unknown field:
// refused before ITK's NrrdIO, which aborts formatting its complaint about a long line.
TEST_F(CLIBadInput, NrrdHeadersNrrdIOCannotParseAreRefused) {
  std::string garbage(1200, '\x8b');
  for (std::size_t i = 0; i < garbage.size(); ++i) garbage[i] = static_cast<char>(0x80 + (i * 37) % 100);
  const std::string noBlank = dir.file("noblank.nrrd"), unknown = dir.file("unknown.nrrd");
  std::ofstream(noBlank, std::ios::binary) << "NRRD0004\ntype: float\ndimension: 3\nsizes: 8 8 8\nencoding: gzip\n"
                                           << garbage << "\n";
  expectInputError(noBlank, "header line 6 is longer than 1000 characters");
  std::ofstream(unknown, std::ios::binary) << "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 2\nfrobnicate: 3\n"
                                              "encoding: raw\n\n"
                                           << std::string(32, '\0');
  expectInputError(unknown, "header line 5 is not a NRRD field");
}
