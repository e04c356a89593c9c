#include "RunControl.h"

#include <pthread.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <mutex>
#include <thread>

namespace dsc::cli {

namespace {

std::atomic<int> g_signal{0};
std::atomic<int> g_writing{0};
std::atomic<bool> g_reported{false};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void onCancelSignal(int signalNumber) {
  int none = 0;
  g_signal.compare_exchange_strong(none, signalNumber);
}

const char* signalName(int s) {
  return s == SIGTERM ? "SIGTERM" : s == SIGINT ? "SIGINT" : s == SIGHUP ? "SIGHUP" : "a signal";
}

std::string cancelMessage(int s) {
  return std::string("cancelled (") + signalName(s) + "); no output written";
}

std::atomic<bool> g_watchdogRunning{false};

void watchdog(std::chrono::milliseconds grace) {
  using Clock = std::chrono::steady_clock;
  Clock::time_point seen{};
  bool armed = false;
  g_watchdogRunning.store(true);
  while (true) {
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
    const int s = g_signal.load();
    if (s == 0) continue;
    if (!armed) {
      seen = Clock::now();
      armed = true;
    }
    if (g_writing.load() == 0 && Clock::now() - seen >= grace) {
      std::fflush(stdout);
      if (claimCancelReport()) {  // else the run has reported it and is ending
        const std::string line = "DSCSegmentation: error: " + cancelMessage(s) + "\n";
        [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, line.data(), line.size());
      }
      ::_exit(128 + s);
    }
  }
}

}  // namespace

Cancelled::Cancelled(int s) : std::runtime_error(cancelMessage(s)), signalNumber(s) {}

void installCancellation(std::chrono::milliseconds grace) {
  struct sigaction sa {};
  sa.sa_handler = onCancelSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGHUP, &sa, nullptr);  // the terminal closed: as a cancel, no partial outputs
  // Wait until the watchdog runs: the image is read in a forked child next, and a thread
  // still starting (allocating its stack and caches) when the process forks can leave the
  // child an allocator lock that nobody will release.
  std::thread(watchdog, grace).detach();
  while (!g_watchdogRunning.load()) std::this_thread::yield();
}

int cancelSignal() { return g_signal.load(); }

bool claimCancelReport() { return !g_reported.exchange(true); }

void throwIfCancelled() {
  if (const int s = g_signal.load()) throw Cancelled(s);
}

OutputWriting::OutputWriting() { ++g_writing; }
OutputWriting::~OutputWriting() { --g_writing; }

namespace {

// The image is read in a forked child while the heartbeat runs. Around fork() the
// heartbeat is held outside its emission (where it formats and writes, allocating and
// holding stdout's lock), so the child inherits no lock that another thread held.
std::mutex* g_heartbeatMutex = nullptr;

void registerForkQuiet() {
  static std::once_flag once;
  std::call_once(once, [] {
    ::pthread_atfork([] { if (g_heartbeatMutex) g_heartbeatMutex->lock(); },
                     [] { if (g_heartbeatMutex) g_heartbeatMutex->unlock(); },
                     [] { if (g_heartbeatMutex) g_heartbeatMutex->unlock(); });
  });
}

}  // namespace

ProgressReporter::ProgressReporter(Mode mode) : mode_(mode), t0_(std::chrono::steady_clock::now()) {}

ProgressReporter::~ProgressReporter() { stopHeartbeat(); }

void ProgressReporter::stopHeartbeat() {
  if (g_heartbeatMutex == &mutex_) g_heartbeatMutex = nullptr;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  stop_.notify_all();
  if (heartbeat_.joinable()) heartbeat_.join();
}

void ProgressReporter::heartbeat() {
  heartbeatRunning_.store(true);
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_.wait_for(lock, std::chrono::milliseconds(250), [&] { return stopping_; }))
    if (std::chrono::steady_clock::now() - lastEmit_ >= std::chrono::seconds(1) && lastOverall_ >= 0.0)
      emit(lastOverall_, lastStageFraction_);
}

void ProgressReporter::start(const std::string& comment) {
  std::lock_guard<std::mutex> lock(mutex_);
  t0_ = std::chrono::steady_clock::now();
  if (mode_ != Mode::Slicer) return;
  std::string c;  // Slicer cuts the comment at the first '<'
  for (const char ch : comment) c += (ch == '<' || ch == '>' || ch == '&') ? ' ' : ch;
  std::printf("<filter-start>\n<filter-name>%s</filter-name>\n<filter-comment>%s</filter-comment>\n</filter-start>\n",
              name_.c_str(), c.c_str());
  std::fflush(stdout);
  emit(0.0, 0.0);
  if (!heartbeat_.joinable()) {
    registerForkQuiet();
    heartbeat_ = std::thread([this] { heartbeat(); });
    // Started through (stack, caches), so that a fork from here on finds it idle.
    while (!heartbeatRunning_.load()) std::this_thread::yield();
    g_heartbeatMutex = &mutex_;
  }
}

void ProgressReporter::stage(double begin, double end, bool showHuman) {
  std::lock_guard<std::mutex> lock(mutex_);
  begin_ = std::max(begin, std::max(lastOverall_, 0.0));
  end_ = std::max(end, begin_);
  stageLast_ = 0.0;
  showHuman_ = showHuman;
  lastPercent_ = -10;
  emit(begin_, 0.0);
}

void ProgressReporter::stageProgress(double fraction) {
  std::lock_guard<std::mutex> lock(mutex_);
  fraction = std::clamp(fraction, 0.0, 1.0);
  if (fraction < stageLast_) return;
  stageLast_ = fraction;
  if (mode_ == Mode::Human && showHuman_) {
    const int percent = static_cast<int>(100.0 * fraction);
    const auto now = std::chrono::steady_clock::now();
    const bool due = percent != lastPercent_ && now - lastHuman_ >= std::chrono::seconds(2);
    if (percent / 10 != lastPercent_ / 10 || (percent == 100 && lastPercent_ != 100) || due) {
      lastPercent_ = percent;
      lastHuman_ = now;
      std::fprintf(stderr, "DSCSegmentation: %3d %%\n", percent);
      std::fflush(stderr);
    }
  }
  emit(begin_ + (end_ - begin_) * fraction, fraction);
}

void ProgressReporter::emit(double overall, double stageFraction) {
  if (mode_ != Mode::Slicer) return;
  overall = std::clamp(std::max(overall, lastOverall_), 0.0, 1.0);  // never falls
  const auto now = std::chrono::steady_clock::now();
  const bool quiet = now - lastEmit_ < std::chrono::seconds(1);
  if (overall < lastOverall_ + 0.005 && quiet && !(overall == 1.0 && lastOverall_ < 1.0) && lastOverall_ >= 0.0)
    return;
  lastOverall_ = overall;
  lastStageFraction_ = stageFraction;
  lastEmit_ = now;
  std::printf("<filter-progress>%.4f</filter-progress>\n<filter-stage-progress>%.4f</filter-stage-progress>\n",
              overall, stageFraction);
  std::fflush(stdout);
}

void ProgressReporter::end() {
  stopHeartbeat();
  std::lock_guard<std::mutex> lock(mutex_);
  if (mode_ != Mode::Slicer) return;
  emit(1.0, 1.0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  std::printf("<filter-end>\n<filter-name>%s</filter-name>\n<filter-time>%.3f</filter-time>\n</filter-end>\n",
              name_.c_str(), seconds);
  std::fflush(stdout);
}

}  // namespace dsc::cli
