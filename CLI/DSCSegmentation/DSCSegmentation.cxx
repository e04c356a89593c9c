// DSCSegmentation INPUT OUTPUT.vtu [options]: the project's main program.
// Stages: parse options -> check the output path -> load the input -> (--info: report)
// -> segmentation (not implemented yet).
#include <iostream>

#include "ErrorReporting.h"
#include "InfoReport.h"
#include "InputLoading.h"
#include "SegmentationOptions.h"
#include "dsc/image/OtsuThresholds.h"
#include "dsc/io/OutputPath.h"

namespace {

int run(int argc, char** argv) {
  using namespace dsc::cli;
  const ParsedCommandLine parsed = parseSegmentationOptions(argc, argv);
  if (parsed.exitNow) return 0;
  const SegmentationOptions& options = parsed.options;
  dsc::requireWritableOutput(options.output);  // before any work
  const LoadedInput input = loadInput(options);
  const std::vector<double> thresholds = dsc::otsuThresholds(input.rescaled, options.phases, 256);
  if (options.info) {
    printInfo(std::cout, input, options, thresholds);
    return 0;
  }
  reportError("DSCSegmentation", "the segmentation is not implemented yet (use --info to describe the input)");
  return 3;
}

}  // namespace

int main(int argc, char** argv) {
  return dsc::cli::runGuarded("DSCSegmentation", [&] { return run(argc, argv); });
}
