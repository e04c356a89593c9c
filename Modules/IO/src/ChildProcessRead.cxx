#include "ChildProcessRead.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <new>
#include <string>

#include <itkMultiThreaderBase.h>

#include "dsc/Error.h"
#include "dsc/HugePages.h"
#include "dsc/SystemMemory.h"

#if defined(__SANITIZE_ADDRESS__)
#define DSCSEG_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DSCSEG_ASAN 1
#endif
#endif

namespace dsc::detail {
namespace {

// What the child sends: a status byte, then the error message or the image. Numbers
// in the machine's own byte order (parent and child are one program).
enum Status : std::uint8_t { kImage = 1, kInputError = 2, kParameterError = 3, kOutOfMemory = 4, kOtherError = 5 };
constexpr char kMagic[8] = {'D', 'S', 'C', 'I', 'M', 'G', '1', '\0'};

class Encoder {
 public:
  template <typename T>
  void put(const T& v) {
    buffer_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void put(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    buffer_.append(s);
  }
  void put(const DicomSeriesSummary& s) {
    put(s.uid);
    put(s.description);
    put(s.modality);
    put(static_cast<std::uint64_t>(s.sliceCount));
    put(static_cast<std::uint8_t>(s.localizer));
  }
  const std::string& bytes() const { return buffer_; }

 private:
  std::string buffer_;
};

class Decoder {
 public:
  Decoder(const char* data, std::size_t size) : p_(data), end_(data + size) {}
  template <typename T>
  T get() {
    T v;
    need(sizeof v);
    std::memcpy(&v, p_, sizeof v);
    p_ += sizeof v;
    return v;
  }
  std::string getString() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s(p_, n);
    p_ += n;
    return s;
  }
  DicomSeriesSummary getSeries() {
    DicomSeriesSummary s;
    s.uid = getString();
    s.description = getString();
    s.modality = getString();
    s.sliceCount = static_cast<std::size_t>(get<std::uint64_t>());
    s.localizer = get<std::uint8_t>() != 0;
    return s;
  }
  std::size_t offset(const char* base) const { return static_cast<std::size_t>(p_ - base); }
  std::size_t left() const { return static_cast<std::size_t>(end_ - p_); }

 private:
  void need(std::uint64_t n) const {
    if (n > left()) throw InternalError("image from the reading process: truncated");
  }
  const char* p_;
  const char* end_;
};

bool writeAll(int fd, const char* data, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, data, std::min<std::size_t>(n, std::size_t{1} << 30));
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    data += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

bool readAll(int fd, char* data, std::size_t n, off_t at) {
  while (n > 0) {
    const ssize_t r = ::pread(fd, data, std::min<std::size_t>(n, std::size_t{1} << 30), at);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    data += r;
    at += r;
    n -= static_cast<std::size_t>(r);
  }
  return true;
}

void sendError(int fd, Status status, const std::string& message) {
  Encoder e;
  for (char c : kMagic) e.put(c);
  e.put(static_cast<std::uint8_t>(status));
  e.put(message);
  writeAll(fd, e.bytes().data(), e.bytes().size());
}

void sendImage(int fd, const LoadedImage& image) {
  Encoder e;
  for (char c : kMagic) e.put(c);
  e.put(static_cast<std::uint8_t>(kImage));
  const ImageGeometry& g = image.volume.geometry;
  for (int v : g.size) e.put(static_cast<std::int32_t>(v));
  for (double v : g.spacing) e.put(v);
  for (double v : g.origin) e.put(v);
  for (double v : g.direction) e.put(v);
  const ImageInfo& info = image.info;
  e.put(info.path);
  e.put(info.format);
  e.put(info.pixelType);
  e.put(info.series);
  e.put(static_cast<std::uint64_t>(info.allSeries.size()));
  for (const auto& s : info.allSeries) e.put(s);
  e.put(static_cast<std::uint64_t>(info.notes.size()));
  for (const auto& n : info.notes) e.put(n);
  e.put(static_cast<std::uint8_t>(info.declaredPadding.has_value()));
  if (info.declaredPadding)
    for (double v : *info.declaredPadding) e.put(v);
  e.put(static_cast<std::uint64_t>(image.volume.voxels.size()));
  if (!writeAll(fd, e.bytes().data(), e.bytes().size()) ||
      !writeAll(fd, reinterpret_cast<const char*>(image.volume.voxels.data()),
                image.volume.voxels.size() * sizeof(float)))
    ::_exit(kOtherError);  // no room for the image (tmpfs full): the parent reports it
}

[[noreturn]] void runChild(int fd, const std::function<LoadedImage()>& read, const ChildLimits& limits) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the caller
  const rlimit noCore{0, 0};
  ::setrlimit(RLIMIT_CORE, &noCore);  // a crash on a hostile file leaves no core file
  if (limits.cpuSeconds > 0) {
    const rlimit cpu{limits.cpuSeconds, limits.cpuSeconds + 5};  // SIGXCPU, then SIGKILL
    ::setrlimit(RLIMIT_CPU, &cpu);
  }
#ifndef DSCSEG_ASAN
  if (limits.memoryBytes > 0) {
    const rlimit as{limits.memoryBytes, limits.memoryBytes};
    ::setrlimit(RLIMIT_AS, &as);
  }
#endif
  // Only this thread exists after fork(): ITK must not hand work to a thread pool the
  // parent may have started.
  itk::MultiThreaderBase::SetGlobalDefaultThreader(itk::MultiThreaderBase::ThreaderEnum::Platform);
  itk::MultiThreaderBase::SetGlobalDefaultNumberOfThreads(1);
  try {
    sendImage(fd, read());
  } catch (const InputError& e) {
    sendError(fd, kInputError, e.what());
  } catch (const ParameterError& e) {
    sendError(fd, kParameterError, e.what());
  } catch (const std::bad_alloc&) {
    sendError(fd, kOutOfMemory, "");
  } catch (const std::exception& e) {
    sendError(fd, kOtherError, e.what());
  } catch (...) {
    sendError(fd, kOtherError, "unknown error");
  }
  ::_exit(0);  // no destructors or atexit handlers of the parent's state
}

std::string megabytes(std::uint64_t bytes) { return std::to_string(bytes >> 20) + " MB"; }

// Reads the child's answer; the voxels are moved into place in pieces, each released
// from the memory file once copied, so the image is never held twice.
LoadedImage receive(int fd, const std::string& what, const ChildLimits& limits) {
  struct stat st {};
  if (::fstat(fd, &st) != 0 || st.st_size < static_cast<off_t>(sizeof kMagic + 1))
    throw InputError(what + ": the reader stopped without a result");
  const auto total = static_cast<std::size_t>(st.st_size);
  // The header is small; read it with a bound, then the voxels.
  std::string head(std::min<std::size_t>(total, std::size_t{16} << 20), '\0');
  if (!readAll(fd, head.data(), head.size(), 0)) throw InputError(what + ": the reader's result cannot be read back");
  Decoder d(head.data(), head.size());
  for (char c : kMagic)
    if (d.get<char>() != c) throw InputError(what + ": the reader's result is damaged");
  const auto status = d.get<std::uint8_t>();
  if (status == kInputError) throw InputError(d.getString());
  if (status == kParameterError) throw ParameterError(d.getString());
  if (status == kOutOfMemory)
    throw InputError(what + ": reading needs more than the " + megabytes(limits.memoryBytes) +
                     " of memory this machine has free (a huge or hostile header?)");
  if (status != kImage) throw InputError(what + ": the reader failed: " + d.getString());

  LoadedImage out;
  ImageGeometry& g = out.volume.geometry;
  for (int& v : g.size) v = d.get<std::int32_t>();
  for (double& v : g.spacing) v = d.get<double>();
  for (double& v : g.origin) v = d.get<double>();
  for (double& v : g.direction) v = d.get<double>();
  ImageInfo& info = out.info;
  info.path = d.getString();
  info.format = d.getString();
  info.pixelType = d.getString();
  info.series = d.getSeries();
  for (auto n = d.get<std::uint64_t>(); n > 0; --n) info.allSeries.push_back(d.getSeries());
  for (auto n = d.get<std::uint64_t>(); n > 0; --n) info.notes.push_back(d.getString());
  if (d.get<std::uint8_t>() != 0) {
    std::array<double, 2> range{};
    for (double& v : range) v = d.get<double>();
    info.declaredPadding = range;
  }
  const auto count = d.get<std::uint64_t>();
  const std::size_t start = d.offset(head.data());
  if (count > (total - start) / sizeof(float) || (total - start) != count * sizeof(float))
    throw InputError(what + ": the reader's result is incomplete");
  head.clear();
  head.shrink_to_fit();

  resizeOnHugePages(out.volume.voxels, static_cast<std::size_t>(count));
  char* dst = reinterpret_cast<char*>(out.volume.voxels.data());
  constexpr std::size_t kPiece = std::size_t{64} << 20;
  for (std::size_t done = 0; done < count * sizeof(float);) {
    const std::size_t n = std::min(kPiece, count * sizeof(float) - done);
    const auto at = static_cast<off_t>(start + done);
    if (!readAll(fd, dst + done, n, at)) throw InputError(what + ": the reader's result cannot be read back");
    ::fallocate(fd, FALLOC_FL_PUNCH_HOLE | FALLOC_FL_KEEP_SIZE, at, static_cast<off_t>(n));
    done += n;
  }
  return out;
}

std::string signalText(int sig) {
  const char* name = ::sigdescr_np(sig);
  return name ? std::string(name) : "signal " + std::to_string(sig);
}

}  // namespace

ChildLimits defaultChildLimits() {
  ChildLimits l;
  const std::uint64_t available = availableMemoryBytes();  // 0: unknown, then no cap
  l.memoryBytes = available > 0 ? std::max<std::uint64_t>(available, std::uint64_t{1} << 30) : 0;
  l.cpuSeconds = 600;
  return l;
}

LoadedImage readInChildProcess(const std::function<LoadedImage()>& read, const std::string& what,
                               const ChildLimits& limits) {
  // Where no child can be had (a sandbox without memfd, no memory or process slot left
  // for fork), the reading happens here, behind the header checks alone.
  auto here = [&](const char* why) {
    LoadedImage image = read();
    image.info.notes.push_back(std::string("read without a child process (") + why + ")");
    return image;
  };
  const int fd = ::memfd_create("dscseg-image", MFD_CLOEXEC);
  if (fd < 0) return here(std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};

  // The address space the child may grow by: what it has now (libraries, stacks) plus
  // the limit.
  ChildLimits childLimits = limits;
  if (childLimits.memoryBytes > 0) {
    long pages = 0;
    if (FILE* f = std::fopen("/proc/self/statm", "r")) {
      if (std::fscanf(f, "%ld", &pages) != 1) pages = 0;
      std::fclose(f);
    }
    childLimits.memoryBytes += static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
  }

  std::fflush(nullptr);  // nothing buffered is written twice
  const pid_t pid = ::fork();
  if (pid < 0) return here(std::strerror(errno));
  if (pid == 0) runChild(fd, read, childLimits);

  int status = 0;
  rusage usage{};
  while (::wait4(pid, &status, 0, &usage) < 0) {
    if (errno != EINTR) throw InputError(what + ": lost the reading process (" + std::strerror(errno) + ")");
  }
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const double cpu = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                       1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
    if (sig == SIGXCPU || (sig == SIGKILL && limits.cpuSeconds > 0 && cpu >= limits.cpuSeconds))
      throw InputError(what + ": reading took more than " + std::to_string(limits.cpuSeconds) +
                       " s of CPU time and was stopped (a corrupt or hostile file?)");
    if (sig == SIGKILL)
      throw InputError(what + ": the reading process was killed (out of memory?)");
    throw InputError(what + ": the reader crashed on this file (" + signalText(sig) +
                     "): corrupt or hostile data");
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw InputError(what + ": the reader stopped (exit status " + std::to_string(WEXITSTATUS(status)) +
                     "; out of memory or temporary space?)");
  return receive(fd, what, limits);
}

}  // namespace dsc::detail
