#include "tools/pipeline/isolated_import.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <new>

#include "engine/content/content_error.h"

#if defined(__SANITIZE_ADDRESS__)
#define WALKER_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define WALKER_UNDER_ASAN 1
#endif
#endif

namespace pipeline {
namespace {

using engine::ContentError;

enum Tag : uint8_t { kAnswer = 'A', kContentError = 'C', kOutOfMemory = 'M', kOtherError = 'X' };

void Append(std::vector<uint8_t>& out, const std::string& s) {
  const uint64_t n = s.size();
  const uint8_t* p = reinterpret_cast<const uint8_t*>(&n);
  out.insert(out.end(), p, p + sizeof n);
  out.insert(out.end(), s.begin(), s.end());
}

bool Take(const std::vector<uint8_t>& in, size_t* at, std::string* s) {
  uint64_t n = 0;
  if (in.size() - *at < sizeof n) return false;
  std::memcpy(&n, in.data() + *at, sizeof n);
  *at += sizeof n;
  if (n > in.size() - *at) return false;
  s->assign(reinterpret_cast<const char*>(in.data() + *at), size_t(n));
  *at += size_t(n);
  return true;
}

void WriteAll(int fd, const std::vector<uint8_t>& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += size_t(n);
  }
}

// This process's resident memory now, in bytes.
uint64_t ResidentBytes() {
  long pages = 0, resident = 0;
  if (FILE* statm = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(statm, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(statm);
  }
  return uint64_t(resident) * uint64_t(sysconf(_SC_PAGESIZE));
}

// The most resident memory this process has had, in bytes.
uint64_t PeakResidentBytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return uint64_t(usage.ru_maxrss) * 1024;  // kilobytes on Linux
}

[[noreturn]] void RunChild(int fd, const ChildLimits& limits,
                           const std::function<std::vector<uint8_t>()>& work) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive a parent that was killed itself
  const rlim_t cpu = rlim_t(std::ceil(limits.seconds)) + 1;
  const rlimit cpuLimit{cpu, cpu + 1};
  setrlimit(RLIMIT_CPU, &cpuLimit);  // a second guard beside the parent's clock
  if (ChildMemoryLimitApplies() && limits.memoryBytes > 0) {
    const rlimit memory{rlim_t(limits.memoryBytes), rlim_t(limits.memoryBytes)};
    setrlimit(RLIMIT_AS, &memory);
  }
  const uint64_t residentAtStart = ResidentBytes();
  std::vector<uint8_t> answer;
  try {
    std::vector<uint8_t> bytes = work();
    // Without RLIMIT_AS (sanitizer builds) the limit is checked after the fact: the child's peak
    // resident memory, which starts at the parent's at the fork, may not grow past it.
    if (!ChildMemoryLimitApplies() && limits.memoryBytes > 0 &&
        PeakResidentBytes() > residentAtStart + limits.memoryBytes)
      throw std::bad_alloc();
    answer.reserve(bytes.size() + 1);
    answer.push_back(kAnswer);
    answer.insert(answer.end(), bytes.begin(), bytes.end());
  } catch (const ContentError& e) {
    answer = {kContentError};
    Append(answer, e.File());
    Append(answer, e.Problem());
  } catch (const std::bad_alloc&) {
    answer = {kOutOfMemory};
  } catch (const std::exception& e) {
    answer = {kOtherError};
    Append(answer, e.what());
  } catch (...) {
    answer = {kOtherError};
    Append(answer, "an unknown exception");
  }
  WriteAll(fd, answer);
  close(fd);
  _exit(0);
}

std::string MiB(uint64_t bytes) {
  return std::to_string(bytes >> 20) + " MiB";
}

}  // namespace

bool ChildMemoryLimitApplies() {
#ifdef WALKER_UNDER_ASAN
  return false;
#else
  return true;
#endif
}

std::vector<uint8_t> RunInChildProcess(const std::string& file, const ChildLimits& limits,
                                       const std::function<std::vector<uint8_t>()>& work) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0)
    throw ContentError(file,
                       std::string("cannot start the importer process: ") + std::strerror(errno));
  const pid_t child = fork();
  if (child < 0) {
    const int error = errno;
    close(fds[0]);
    close(fds[1]);
    throw ContentError(file,
                       std::string("cannot start the importer process: ") + std::strerror(error));
  }
  if (child == 0) {
    close(fds[0]);
    RunChild(fds[1], limits, work);
  }
  close(fds[1]);

  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>(std::max(0.0, limits.seconds)));
  std::vector<uint8_t> answer;
  bool timedOut = false;
  uint8_t chunk[1 << 16];
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) {
      timedOut = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = poll(&p, 1, int(std::min<int64_t>(left.count(), 1000)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    const ssize_t n = read(fds[0], chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // the child closed its end: answered, or died
    answer.insert(answer.end(), chunk, chunk + n);
  }
  close(fds[0]);
  if (timedOut) kill(child, SIGKILL);
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }

  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%g", limits.seconds);
  if (timedOut)
    throw ContentError(file, std::string("the importer was still reading the file after ") +
                                 seconds + " s and was stopped; the file is refused");
  if (WIFSIGNALED(status)) {
    const int signal = WTERMSIG(status);
    std::string problem = "the importer crashed on this file (signal " + std::to_string(signal) +
                          ", " + strsignal(signal) + ")";
    if (signal == SIGXCPU) problem = "the importer used more than its CPU time limit";
    if (ChildMemoryLimitApplies() && limits.memoryBytes > 0 && signal == SIGABRT)
      problem += " or ran out of its " + MiB(limits.memoryBytes) + " memory limit";
    throw ContentError(file, problem + "; the file is refused");
  }
  if (answer.empty())
    throw ContentError(file, "the importer stopped without an answer (exit status " +
                                 std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                                 "); the file is refused");
  size_t at = 1;
  std::string first, second;
  switch (answer[0]) {
    case kAnswer:
      answer.erase(answer.begin());
      return answer;
    case kContentError:
      if (Take(answer, &at, &first) && Take(answer, &at, &second))
        throw ContentError(first, second);
      break;
    case kOutOfMemory:
      throw ContentError(file, "the importer ran out of its " + MiB(limits.memoryBytes) +
                                   " memory limit; the file is refused");
    case kOtherError:
      if (Take(answer, &at, &first)) throw ContentError(file, "the importer failed: " + first);
      break;
    default:
      break;
  }
  throw ContentError(file, "the importer's child process sent back a damaged answer");
}

}  // namespace pipeline
