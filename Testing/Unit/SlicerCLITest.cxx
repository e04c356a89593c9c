// DSCSegmentation as a 3D Slicer CLI module, tested the way Slicer uses it: the --xml
// description parsed by a real XML parser (Debian's python3, xml.etree) and checked for
// what Slicer's parser needs; the command line Slicer builds from it (flagged parameters
// in XML order with their defaults, booleans only when true, empty strings omitted,
// --returnparameterfile first, index parameters last) run end to end; the progress tags
// on stdout; the return parameter file; cancelling with SIGTERM.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include "TestSupport.h"

namespace {

using dsc::test::runCommand;

const std::string kSegmentation = dsc::test::binDir() + "/DSCSegmentation";
const std::string kPhantom = dsc::test::binDir() + "/DSCPhantom";
const std::string kPython = "/usr/bin/python3";

std::string quote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string readFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string cur;
  for (const char c : s) {
    if (c == sep) {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  parts.push_back(cur);
  return parts;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

// Runs a shell command with stdout and stderr kept apart.
struct SplitResult {
  int exitCode = -1;
  std::string out, err;
};
SplitResult runSplit(const std::string& commandLine, const dsc::test::TempDir& dir) {
  const std::string o = dir.file("stdout.txt"), e = dir.file("stderr.txt");
  SplitResult r;
  const int status = std::system((commandLine + " >" + quote(o) + " 2>" + quote(e)).c_str());
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readFile(o);
  r.err = readFile(e);
  std::filesystem::remove(o);
  std::filesystem::remove(e);
  return r;
}

// The module description, flattened by xml.etree into tab-separated lines:
//   META <tag> <text>
//   GROUP <advanced> <label> <description>
//   PARAM <tag> <name> <flag> <longflag> <index> <channel> <default> <label> <description>
//         <type> <fileExtensions> <reference> <hasConstraints> <min> <max> <step> <elements>
// A parse error makes python exit non-zero.
const char* kFlattenScript = R"PY(
import sys
import xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
print("ROOT\t" + root.tag)
def text(e, tag):
    c = e.find(tag)
    return "" if c is None or c.text is None else c.text.strip()
for tag in ["category", "title", "description", "version", "documentation-url", "license", "contributor"]:
    print("META\t%s\t%s" % (tag, text(root, tag) if root.find(tag) is not None else "<missing>"))
for group in root.findall("parameters"):
    print("GROUP\t%s\t%s\t%s" % (group.get("advanced", "false"), text(group, "label"), text(group, "description")))
    for p in group:
        if p.tag in ("label", "description"):
            continue
        c = p.find("constraints")
        fields = [p.tag, text(p, "name"), text(p, "flag"), text(p, "longflag"),
                  text(p, "index"), text(p, "channel"), text(p, "default"), text(p, "label"),
                  text(p, "description"), p.get("type", ""), p.get("fileExtensions", ""),
                  p.get("reference", ""), "1" if c is not None else "0",
                  text(c, "minimum") if c is not None else "", text(c, "maximum") if c is not None else "",
                  text(c, "step") if c is not None else "",
                  ",".join((e.text or "").strip() for e in p.findall("element"))]
        print("PARAM\t" + "\t".join(fields))
)PY";

struct XmlParameter {
  std::string tag, name, flag, longflag, index, channel, defaultValue, label, description, type, fileExtensions,
      reference;
  bool hasConstraints = false;
  std::string minimum, maximum, step;
  std::vector<std::string> elements;
  bool advancedGroup = false;
  bool isReturn() const { return channel == "output" && flag.empty() && longflag.empty() && index.empty(); }
};

struct ModuleDescription {
  std::string xml;
  std::map<std::string, std::string> meta;
  std::vector<std::string> groupLabels;
  std::vector<bool> groupAdvanced;
  std::vector<XmlParameter> parameters;
};

ModuleDescription loadDescription(const dsc::test::TempDir& dir) {
  ModuleDescription d;
  const SplitResult xml = runSplit(quote(kSegmentation) + " --xml", dir);
  EXPECT_EQ(xml.exitCode, 0) << xml.err;
  EXPECT_EQ(xml.err, "");
  d.xml = xml.out;
  const std::string xmlPath = dir.file("module.xml"), script = dir.file("flatten.py");
  dsc::test::writeBytes(xmlPath, d.xml);
  dsc::test::writeBytes(script, kFlattenScript);
  const SplitResult flat = runSplit(kPython + " " + quote(script) + " " + quote(xmlPath), dir);
  EXPECT_EQ(flat.exitCode, 0) << "not well-formed XML: " << flat.err;
  bool advanced = false;
  for (const std::string& line : split(flat.out, '\n')) {
    const std::vector<std::string> f = split(line, '\t');
    if (f[0] == "ROOT") d.meta["root"] = f.at(1);
    if (f[0] == "META") d.meta[f.at(1)] = f.at(2);
    if (f[0] == "GROUP") {
      advanced = f.at(1) == "true";
      d.groupLabels.push_back(f.at(2));
      d.groupAdvanced.push_back(advanced);
    }
    if (f[0] == "PARAM") {
      EXPECT_EQ(f.size(), 18u) << line;
      if (f.size() != 18u) continue;
      XmlParameter p;
      p.tag = f[1];
      p.name = f[2];
      p.flag = f[3];
      p.longflag = f[4];
      p.index = f[5];
      p.channel = f[6];
      p.defaultValue = f[7];
      p.label = f[8];
      p.description = f[9];
      p.type = f[10];
      p.fileExtensions = f[11];
      p.reference = f[12];
      p.hasConstraints = f[13] == "1";
      p.minimum = f[14];
      p.maximum = f[15];
      p.step = f[16];
      if (!f[17].empty()) p.elements = split(f[17], ',');
      p.advancedGroup = advanced;
      d.parameters.push_back(p);
    }
  }
  return d;
}

const XmlParameter* find(const ModuleDescription& d, const std::string& name) {
  for (const XmlParameter& p : d.parameters)
    if (p.name == name) return &p;
  return nullptr;
}

bool isValidIdentifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (const char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

// The command line 3D Slicer builds (vtkSlicerCLIModuleLogic): the executable, the
// return parameter file, every flagged parameter in XML order, then the index
// parameters by index. `files` holds the paths Slicer would give to image/geometry/file
// parameters (by name); unassigned ones are left out, as Slicer does.
std::string slicerCommandLine(const ModuleDescription& d, const std::string& returnFile,
                              const std::map<std::string, std::string>& files,
                              const std::map<std::string, std::string>& values = {}) {
  std::string cmd = quote(kSegmentation) + " --returnparameterfile " + quote(returnFile);
  std::map<int, std::string> indexed;
  for (const XmlParameter& p : d.parameters) {
    if (p.isReturn()) continue;
    std::string value = p.defaultValue;
    if (values.count(p.name)) value = values.at(p.name);
    const bool isFile = p.tag == "image" || p.tag == "geometry" || p.tag == "file" || p.tag == "transform" ||
                        p.tag == "table";
    if (isFile) value = files.count(p.name) ? files.at(p.name) : "";
    if (!p.index.empty()) {
      indexed[std::stoi(p.index)] = value;
      continue;
    }
    const std::string flag = p.longflag.empty() ? "-" + p.flag : "--" + p.longflag;
    if (p.tag == "boolean") {
      if (value == "true") cmd += " " + flag;
    } else if (isFile || p.tag == "string" || p.tag == "directory" || p.tag.find("-vector") != std::string::npos) {
      if (!value.empty()) cmd += " " + flag + " " + quote(value);
    } else {
      cmd += " " + flag + " " + quote(value);
    }
  }
  for (const auto& [index, value] : indexed) cmd += " " + quote(value);
  return cmd;
}

// Every "<tag>...</tag>" value in order.
std::vector<std::string> tagValues(const std::string& text, const std::string& tag) {
  std::vector<std::string> values;
  const std::string open = "<" + tag + ">", close = "</" + tag + ">";
  for (std::size_t at = text.find(open); at != std::string::npos; at = text.find(open, at + 1)) {
    const std::size_t end = text.find(close, at);
    if (end == std::string::npos) break;
    values.push_back(text.substr(at + open.size(), end - at - open.size()));
  }
  return values;
}

std::map<std::string, std::string> readReturnParameters(const std::string& path) {
  std::map<std::string, std::string> values;
  std::istringstream in(readFile(path));
  std::string line;
  while (std::getline(in, line)) {
    if (trim(line).empty()) continue;
    const std::size_t eq = line.find('=');
    EXPECT_NE(eq, std::string::npos) << "not 'name = value': " << line;
    if (eq == std::string::npos) continue;
    values[trim(line.substr(0, eq))] = trim(line.substr(eq + 1));
  }
  return values;
}

class SlicerCLI : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kPython)) GTEST_SKIP() << kPython << " is needed to parse the XML";
    description = loadDescription(dir);
    image = dir.file("phantom.nrrd");
    const auto made = runCommand(quote(kPhantom) + " --size 32,32,32 --noise-variance 0.005 " + quote(image) + " " +
                                 quote(dir.file("truth.nrrd")));
    ASSERT_EQ(made.exitCode, 0) << made.output;
  }
  dsc::test::TempDir dir;     // inputs and scratch
  dsc::test::TempDir outDir;  // outputs only
  ModuleDescription description;
  std::string image;
};

TEST_F(SlicerCLI, XmlIsWellFormedAndComplete) {
  const ModuleDescription& d = description;
  EXPECT_EQ(d.xml.rfind("<?xml", 0), 0u) << d.xml.substr(0, 80);
  EXPECT_EQ(d.meta.at("root"), "executable");
  EXPECT_EQ(d.meta.at("category"), "Segmentation");
  EXPECT_EQ(d.meta.at("license"), "Apache-2.0");
  for (const char* t : {"title", "description", "version", "documentation-url", "contributor"})
    EXPECT_FALSE(d.meta.at(t).empty() || d.meta.at(t) == "<missing>") << t;
  ASSERT_GE(d.groupLabels.size(), 3u);
  for (const std::string& l : d.groupLabels) EXPECT_FALSE(l.empty());
  EXPECT_NE(std::find(d.groupAdvanced.begin(), d.groupAdvanced.end(), true), d.groupAdvanced.end());

  std::set<std::string> names, flags, indices;
  int returns = 0;
  for (const XmlParameter& p : d.parameters) {
    SCOPED_TRACE(p.name);
    EXPECT_TRUE(isValidIdentifier(p.name)) << "Slicer needs a C identifier as <name>";
    EXPECT_TRUE(names.insert(p.name).second) << "duplicate name";
    EXPECT_FALSE(p.label.empty());
    EXPECT_FALSE(p.description.empty());
    const bool isFile = p.tag == "image" || p.tag == "geometry" || p.tag == "file";
    if (isFile) {
      EXPECT_TRUE(p.channel == "input" || p.channel == "output") << "files need a channel";
    }
    if (p.isReturn()) {
      ++returns;
      EXPECT_TRUE(p.tag == "integer" || p.tag == "double" || p.tag == "double-vector") << p.tag;
      continue;
    }
    EXPECT_TRUE(p.index.empty() != (p.flag.empty() && p.longflag.empty())) << "a flag or an index, not both";
    if (!p.longflag.empty()) {
      EXPECT_TRUE(isValidIdentifier(p.longflag)) << "Slicer rejects this longflag: " << p.longflag;
      EXPECT_TRUE(flags.insert(p.longflag).second) << "duplicate longflag";
    }
    if (!p.flag.empty()) {
      EXPECT_EQ(p.flag.size(), 1u);
    }
    if (!p.index.empty()) {
      EXPECT_TRUE(indices.insert(p.index).second) << "duplicate index";
    }
    if (p.hasConstraints) {
      const double lo = std::stod(p.minimum), hi = std::stod(p.maximum), def = std::stod(p.defaultValue);
      EXPECT_LT(lo, hi);
      EXPECT_GT(std::stod(p.step), 0.0);
      EXPECT_LE(lo, def);
      EXPECT_LE(def, hi);
    }
    if (p.tag == "string-enumeration") {
      EXPECT_FALSE(p.elements.empty());
      EXPECT_NE(std::find(p.elements.begin(), p.elements.end(), p.defaultValue), p.elements.end());
    }
  }
  EXPECT_EQ(indices, (std::set<std::string>{"0", "1"}));

  // The parameters Slicer reads: input, outputs and their types.
  const XmlParameter* in = find(d, "inputVolume");
  ASSERT_TRUE(in);
  EXPECT_EQ(in->tag, "image");
  EXPECT_EQ(in->type, "scalar");
  EXPECT_EQ(in->index, "0");
  EXPECT_EQ(in->channel, "input");
  const XmlParameter* mesh = find(d, "outputMesh");
  ASSERT_TRUE(mesh);
  EXPECT_EQ(mesh->tag, "geometry");
  EXPECT_EQ(mesh->type, "model");
  EXPECT_EQ(mesh->fileExtensions, ".vtu");
  EXPECT_EQ(mesh->index, "1");
  EXPECT_EQ(mesh->channel, "output");
  const XmlParameter* labels = find(d, "outputLabelMap");
  ASSERT_TRUE(labels);
  EXPECT_EQ(labels->tag, "image");
  EXPECT_EQ(labels->type, "label");
  EXPECT_EQ(labels->reference, "inputVolume");
  EXPECT_EQ(labels->longflag, "labelmap");
  EXPECT_EQ(labels->channel, "output");
  for (const char* n : {"phases", "alpha", "edgeVoxels", "maxIterations"}) {
    const XmlParameter* p = find(d, n);
    ASSERT_TRUE(p) << n;
    EXPECT_TRUE(p->hasConstraints) << n;
    EXPECT_FALSE(p->advancedGroup) << n;
  }
  for (const char* n : {"relabelInterval", "init", "exportFiles", "statsFile", "phaseNames", "previewFile"}) {
    const XmlParameter* p = find(d, n);
    ASSERT_TRUE(p) << n;
    EXPECT_TRUE(p->advancedGroup) << n;
  }
  EXPECT_EQ(find(d, "init")->elements, (std::vector<std::string>{"mixture", "otsu"}));
  EXPECT_EQ(find(d, "phases")->defaultValue, "3");
  EXPECT_EQ(find(d, "alpha")->defaultValue, "0.1");
  EXPECT_EQ(find(d, "maxIterations")->defaultValue, "200");
  EXPECT_EQ(returns, 4);
  for (const char* n : {"phaseMeans", "phaseVolumes", "iterations", "finalEnergy"}) {
    ASSERT_TRUE(find(d, n)) << n;
    EXPECT_TRUE(find(d, n)->isReturn()) << n;
  }
}

// Every flag in the XML is an option of the parser (the table feeds both; this checks it).
TEST_F(SlicerCLI, EveryXmlFlagIsAcceptedByTheParser) {
  for (const XmlParameter& p : description.parameters) {
    if (p.longflag.empty()) continue;
    SCOPED_TRACE(p.longflag);
    std::string value = p.defaultValue;
    if (p.tag == "image") value = image;
    if (p.tag == "file") value = outDir.file("x" + p.fileExtensions);
    if (p.tag == "string-vector") value = p.name == "exportFiles" ? outDir.file("x.msh") : "a,b,c";
    if (p.tag == "double-vector") value = p.name == "window" ? "-1000,400" : "1,99";
    std::string cmd = quote(kSegmentation) + " " + quote(image) + " " + quote(outDir.file("m.vtu")) + " --info --" +
                      p.longflag;
    if (p.tag != "boolean") cmd += " " + quote(value);
    const auto r = runCommand(cmd);
    EXPECT_EQ(r.output.find("Couldn't find match"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("PARSE ERROR"), std::string::npos) << r.output;
  }
  EXPECT_EQ(dsc::test::fileCount(outDir.path()), 0u);
}

TEST_F(SlicerCLI, DefaultCommandLineRunsEndToEnd) {
  const std::string mesh = outDir.file("mesh.vtu"), params = outDir.file("return.params");
  const std::string cmd = slicerCommandLine(description, params, {{"inputVolume", image}, {"outputMesh", mesh}});
  const SplitResult r = runSplit(cmd, dir);
  ASSERT_EQ(r.exitCode, 0) << cmd << "\n" << r.err;
  EXPECT_EQ(r.err, "") << "Slicer shows anything on stderr as an error";
  EXPECT_TRUE(std::filesystem::exists(mesh));
  const std::string vtu = readFile(mesh);
  EXPECT_NE(vtu.find("UnstructuredGrid"), std::string::npos);
  EXPECT_NE(vtu.find("Name=\"labels\""), std::string::npos);

  // Progress tags: a start with name and comment, progress in [0,1] and monotone, an end.
  const std::string& out = r.out;
  const std::size_t start = out.find("<filter-start>"), end = out.find("<filter-end>");
  ASSERT_NE(start, std::string::npos) << out;
  ASSERT_NE(end, std::string::npos) << out;
  EXPECT_LT(start, end);
  const std::string startBlock = out.substr(start, out.find("</filter-start>") - start);
  EXPECT_EQ(tagValues(startBlock, "filter-name"), (std::vector<std::string>{"DSCSegmentation"}));
  ASSERT_EQ(tagValues(startBlock, "filter-comment").size(), 1u);
  EXPECT_EQ(tagValues(startBlock, "filter-comment")[0].find('<'), std::string::npos);
  const std::string endBlock = out.substr(end, out.find("</filter-end>") - end);
  EXPECT_EQ(tagValues(endBlock, "filter-name"), (std::vector<std::string>{"DSCSegmentation"}));
  ASSERT_EQ(tagValues(endBlock, "filter-time").size(), 1u);
  EXPECT_GE(std::stod(tagValues(endBlock, "filter-time")[0]), 0.0);
  const std::vector<std::string> progress = tagValues(out, "filter-progress");
  ASSERT_GE(progress.size(), 3u) << out;
  double last = -1.0;
  for (const std::string& v : progress) {
    char* stop = nullptr;
    const double x = std::strtod(v.c_str(), &stop);
    EXPECT_EQ(*stop, '\0') << v;
    EXPECT_GE(x, 0.0);
    EXPECT_LE(x, 1.0);
    EXPECT_GE(x, last) << "progress went back";
    last = x;
  }
  EXPECT_DOUBLE_EQ(last, 1.0);
  for (const std::string& v : tagValues(out, "filter-stage-progress")) {
    EXPECT_GE(std::stod(v), 0.0);
    EXPECT_LE(std::stod(v), 1.0);
  }
  EXPECT_LT(out.rfind("<filter-progress>"), end) << "progress after the end";
  // Balanced tags.
  for (const char* t : {"filter-start", "filter-end", "filter-progress", "filter-stage-progress", "filter-name"}) {
    std::string open = std::string("<") + t + ">", close = std::string("</") + t + ">";
    std::size_t opens = 0, closes = 0;
    for (auto p = out.find(open); p != std::string::npos; p = out.find(open, p + 1)) ++opens;
    for (auto p = out.find(close); p != std::string::npos; p = out.find(close, p + 1)) ++closes;
    EXPECT_EQ(opens, closes) << t;
  }

  // The return parameters, named as in the XML.
  const auto values = readReturnParameters(params);
  for (const XmlParameter& p : description.parameters)
    if (p.isReturn()) {
      EXPECT_EQ(values.count(p.name), 1u) << p.name;
    }
  EXPECT_EQ(values.size(), 4u);
  ASSERT_EQ(split(values.at("phaseMeans"), ',').size(), 3u);
  ASSERT_EQ(split(values.at("phaseVolumes"), ',').size(), 3u);
  double volume = 0.0, previousMean = -1e300;
  for (const std::string& v : split(values.at("phaseVolumes"), ',')) volume += std::stod(v);
  EXPECT_NEAR(volume, 32.0 * 32.0 * 32.0, 1.0) << "phantom spacing 1 mm: the box volume";
  for (const std::string& v : split(values.at("phaseMeans"), ',')) {
    EXPECT_GT(std::stod(v), previousMean) << "means increase with the label";
    previousMean = std::stod(v);
  }
  EXPECT_GE(std::stoi(values.at("iterations")), 1);
  EXPECT_TRUE(std::isfinite(std::stod(values.at("finalEnergy"))));
}

// Slicer passes every parameter, the default --init mixture and --phases 3 too: an
// initial label map of three labels starts the run all the same.
TEST_F(SlicerCLI, InitialLabelsFromSlicerFlags) {
  const std::map<std::string, std::string> files = {
      {"inputVolume", image},
      {"outputMesh", outDir.file("mesh.vtu")},
      {"initialLabels", dir.file("truth.nrrd")},
      {"statsFile", outDir.file("stats.json")},
  };
  const std::string cmd = slicerCommandLine(description, outDir.file("return.params"), files, {});
  ASSERT_NE(cmd.find("--init 'mixture'"), std::string::npos) << cmd;
  const SplitResult r = runSplit(cmd, dir);
  ASSERT_EQ(r.exitCode, 0) << cmd << "\n" << r.err;
  EXPECT_NE(readFile(outDir.file("stats.json")).find("\"init\": \"labels\""), std::string::npos);
}

TEST_F(SlicerCLI, EveryOutputFromSlicerFlags) {
  const std::map<std::string, std::string> files = {
      {"inputVolume", image},
      {"outputMesh", outDir.file("mesh.vtu")},
      {"outputLabelMap", outDir.file("labels.nrrd")},
      {"statsFile", outDir.file("stats.json")},
      {"previewFile", outDir.file("preview.png")},
  };
  const std::map<std::string, std::string> values = {
      {"exportFiles", outDir.file("mesh.msh") + "," + outDir.file("mesh.inp")},
      {"phaseNames", "air,tissue,bone"},
      {"maxIterations", "30"},
      {"init", "otsu"},
  };
  const std::string cmd = slicerCommandLine(description, outDir.file("return.params"), files, values);
  const SplitResult r = runSplit(cmd, dir);
  ASSERT_EQ(r.exitCode, 0) << cmd << "\n" << r.err;
  for (const char* f : {"mesh.vtu", "labels.nrrd", "labels.ctbl", "stats.json", "preview.png", "mesh.msh", "mesh.inp",
                        "return.params"})
    EXPECT_TRUE(std::filesystem::exists(outDir.file(f))) << f;
  EXPECT_EQ(dsc::test::fileCount(outDir.path()), 8u) << "no temporary files left";
  EXPECT_NE(readFile(outDir.file("stats.json")).find("\"tissue\""), std::string::npos);

  // The label map: uint8 (what the Segment Editor imports).
  const std::string nrrd = readFile(outDir.file("labels.nrrd"));
  EXPECT_NE(nrrd.find("\ntype: unsigned char\n"), std::string::npos) << nrrd.substr(0, 300);
  EXPECT_NE(nrrd.find("\nsizes: 32 32 32\n"), std::string::npos);
  // The colour table as Slicer's vtkMRMLColorTableStorageNode reads it: '#' comments,
  // then "index name R G B A" with 0..255 integers (and some value above 1).
  std::istringstream table(readFile(outDir.file("labels.ctbl")));
  std::string line;
  std::vector<std::string> names;
  int above1 = 0;
  while (std::getline(table, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    int index = -1, rgba[4] = {-1, -1, -1, -1};
    std::string name, rest;
    row >> index >> name >> rgba[0] >> rgba[1] >> rgba[2] >> rgba[3];
    ASSERT_FALSE(row.fail()) << line;
    EXPECT_FALSE(row >> rest) << "extra fields: " << line;
    EXPECT_EQ(index, static_cast<int>(names.size()));
    for (const int c : rgba) {
      EXPECT_GE(c, 0);
      EXPECT_LE(c, 255);
      above1 += c > 1;
    }
    names.push_back(name);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"air", "tissue", "bone"}));
  EXPECT_GT(above1, 0);
}

TEST_F(SlicerCLI, HumanInterfaceKeepsProgressOnStderr) {
  const SplitResult r = runSplit(quote(kSegmentation) + " " + quote(image) + " " + quote(outDir.file("m.vtu")), dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out.find("<filter-"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("DSCSegmentation: 100 %"), std::string::npos) << r.err;
  // --slicer-progress switches to the tags without a return parameter file.
  const SplitResult s = runSplit(quote(kSegmentation) + " " + quote(image) + " " + quote(outDir.file("n.vtu")) +
                                     " --slicer-progress --max_iterations 5",
                                 dir);
  ASSERT_EQ(s.exitCode, 0) << s.err;
  EXPECT_NE(s.out.find("<filter-end>"), std::string::npos) << s.out;
  EXPECT_EQ(s.err, "");
}

// Slicer's Cancel: SIGTERM (or SIGHUP) stops the run within a second or so, with a non-zero status,
// one error line and no output (not even a temporary file).
TEST_F(SlicerCLI, SigtermStopsQuicklyAndLeavesNoOutput) {
  // A run of several seconds, so that the latest signal (2.5 s) still finds it segmenting.
  const std::string big = dir.file("big.nrrd");
  const auto made = runCommand(quote(kPhantom) + " --size 128,128,128 --noise-variance 0.01 " + quote(big) + " " +
                               quote(dir.file("bigtruth.nrrd")));
  ASSERT_EQ(made.exitCode, 0) << made.output;
  const std::string err = dir.file("err.txt"), out = dir.file("out.txt");
  const std::vector<std::string> args = {kSegmentation, "--returnparameterfile", outDir.file("return.params"),
                                         "--labelmap", outDir.file("labels.nrrd"), "--stats",
                                         outDir.file("stats.json"), big, outDir.file("mesh.vtu")};
  // SIGHUP (a closed terminal or ssh session) is a cancel too.
  for (const auto& [delayMs, signal] : {std::pair{1000, SIGTERM}, std::pair{2500, SIGTERM}, std::pair{1500, SIGHUP}}) {
    SCOPED_TRACE(std::to_string(delayMs) + " ms, signal " + std::to_string(signal));
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      std::freopen(out.c_str(), "w", stdout);
      std::freopen(err.c_str(), "w", stderr);
      std::vector<char*> argv;
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(delayMs));
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, WNOHANG), 0) << "finished before the signal; use a bigger phantom";
    const auto t0 = std::chrono::steady_clock::now();
    ASSERT_EQ(::kill(pid, signal), 0);
    pid_t done = 0;
    while ((done = ::waitpid(pid, &status, WNOHANG)) == 0 &&
           std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5))
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (done == 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      FAIL() << "still running 5 s after SIGTERM";
    }
    EXPECT_LT(seconds, 2.0);
    ASSERT_TRUE(WIFEXITED(status)) << "ended by a signal, not by its handler";
    EXPECT_NE(WEXITSTATUS(status), 0);
    const std::string message = readFile(err);
    EXPECT_EQ(message.rfind("DSCSegmentation: error: cancelled", 0), 0u) << message;
    EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
    EXPECT_EQ(dsc::test::fileCount(outDir.path()), 0u) << "partial output left";
    EXPECT_NE(readFile(out).find("<filter-start>"), std::string::npos);
  }
}

}  // namespace
