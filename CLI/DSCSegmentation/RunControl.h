// What the running program tells its caller and how the caller stops it: progress (a
// human display on stderr, or 3D Slicer's <filter-...> tags on stdout) and cancellation
// by SIGTERM/SIGINT (what Slicer's Cancel sends).
#pragma once

#include <chrono>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

namespace dsc::cli {

// Thrown where a cancelled run stops (no output of the run is left behind).
struct Cancelled : std::runtime_error {
  explicit Cancelled(int signalNumber);
  int signalNumber;
};

// Installs handlers for SIGTERM, SIGINT and SIGHUP that only set a flag, and a watchdog thread:
// if the run has not stopped `grace` after the signal and no output is being written
// (see OutputWriting), the watchdog prints the one-line error itself and ends the
// process with status 128 + signal (nothing has been written then, so nothing is left).
void installCancellation(std::chrono::milliseconds grace = std::chrono::milliseconds(800));

// The signal that asked to cancel, 0 while none has.
int cancelSignal();

// Throws Cancelled after a signal.
void throwIfCancelled();

// The one-line cancellation error is printed once: by the watchdog or by the caller of
// the run, whoever claims it first (true for that one). Without the claim both printed
// when the run stopped just as the grace ran out.
bool claimCancelReport();

// While one lives, outputs are being written: the watchdog waits (writes are atomic and
// short; the writing code checks throwIfCancelled between files).
class OutputWriting {
 public:
  OutputWriting();
  ~OutputWriting();
  OutputWriting(const OutputWriting&) = delete;
  OutputWriting& operator=(const OutputWriting&) = delete;
};

// Progress of a run in stages, each a part [begin, end] of the whole.
//  - Slicer: <filter-start>, then <filter-progress> (whole run, 0..1, monotone) and
//    <filter-stage-progress> (current stage) on stdout, flushed, then <filter-end> with
//    the wall time in seconds.
//  - human: a line "DSCSegmentation: NN %" on stderr every 10 % of the stages that ask
//    for it, and at least every 2 seconds while they advance; nothing when quiet.
// Slicer's value is sent when it has grown by 0.005, or after a second without one; a
// heartbeat thread sends the last value again during stages that report nothing for a
// second (reading a big file, building the first mesh, the final quality pass).
class ProgressReporter {
 public:
  enum class Mode { Slicer, Human, Quiet };
  explicit ProgressReporter(Mode mode);
  ~ProgressReporter();
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;

  Mode mode() const { return mode_; }
  void start(const std::string& comment);
  // Starts a stage covering [begin, end] of the run; `showHuman`: the human display
  // shows the stage's percentage.
  void stage(double begin, double end, bool showHuman);
  // Progress within the current stage, 0..1 (values below the last one are ignored).
  void stageProgress(double fraction);
  void end();

 private:
  void emit(double overall, double stageFraction);  // with mutex_ held
  void heartbeat();
  void stopHeartbeat();

  Mode mode_;
  std::string name_ = "DSCSegmentation";
  std::chrono::steady_clock::time_point t0_;
  double begin_ = 0.0, end_ = 0.0, stageLast_ = 0.0, lastOverall_ = -1.0;
  bool showHuman_ = false;
  int lastPercent_ = -10;
  std::chrono::steady_clock::time_point lastHuman_, lastEmit_;
  double lastStageFraction_ = 0.0;
  std::mutex mutex_;  // the state above and stdout, between the run and the heartbeat
  std::condition_variable stop_;
  bool stopping_ = false;
  std::thread heartbeat_;
  std::atomic<bool> heartbeatRunning_{false};
};

}  // namespace dsc::cli
