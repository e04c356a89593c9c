// DSCSegmentationBenchmark phasecount
// The automatic phase count (PhaseCount.h) at the defaults on the accuracy table's
// phantoms (100^3, seed 1: 3 phases at variance 0.003-0.1, 5 phases at 0.02-0.1), the
// electrode phantom (128^3, blur 0.4, variance 0.03) and the real scans of
// ../shared/data (skipped with a message where absent): the count chosen, the true
// count where known, every candidate's energy, and the time.
#pragma once

namespace dsc::bench {

int phaseCountBenchmark(int argc, char** argv);

}  // namespace dsc::bench
