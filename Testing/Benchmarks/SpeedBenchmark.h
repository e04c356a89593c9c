// DSCSegmentationBenchmark speed [cases] [threads] [trace]
//   cases    comma-separated: cement, phantom100, cement256, phantom512, cement512
//            (default cement,phantom100,cement256; cement* need ../shared/data)
//   threads  DSCSeg's threads, 0 = all cores, then also 1 thread for the speed-up
//   trace    print every iteration (energy, displacement, active vertices) to stderr
#pragma once

namespace dsc::bench {

int speedBenchmark(int argc, char** argv);

}  // namespace dsc::bench
