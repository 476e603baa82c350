#include "engine/animation/crowd_workers.h"

#include <chrono>

namespace engine {
namespace {

using Clock = std::chrono::steady_clock;

// How early a worker wakes for an expected job, and how long past its time it waits awake.
constexpr int64_t kLeadNs = 2'000'000, kLingerNs = 2'000'000;
// Intervals outside this range are not predicted: shorter ones keep workers busy anyway, longer
// ones are not a frame loop.
constexpr int64_t kMinPeriodNs = 3'000'000, kMaxPeriodNs = 100'000'000;

int64_t NowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
      .count();
}

}  // namespace

CrowdWorkers::CrowdWorkers(int threads) {
  const int extra = threads > 1 ? threads - 1 : 0;
  workers_.reserve(extra);
  for (int i = 0; i < extra; ++i) workers_.emplace_back(&CrowdWorkers::WorkerLoop, this, i + 1);
}

CrowdWorkers::~CrowdWorkers() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

void CrowdWorkers::Drain(int thread) {
  for (;;) {
    const size_t begin = next_.fetch_add(chunk_, std::memory_order_relaxed);
    if (begin >= count_) return;
    const size_t end = begin + chunk_ < count_ ? begin + chunk_ : count_;
    job_(context_, begin, end, thread);
  }
}

void CrowdWorkers::Run(Job job, void* context, size_t count, size_t chunk) {
  if (count == 0) return;
  if (workers_.empty() || count <= chunk) {
    job(context, 0, count, 0);  // one chunk: waking a worker would cost more than it saves
    return;
  }
  const int64_t now = NowNs();
  if (lastRunNs_ != 0) {
    const int64_t interval = now - lastRunNs_;
    periodNs_ = periodNs_ == 0 ? interval : (3 * periodNs_ + interval) / 4;
  }
  lastRunNs_ = now;
  const bool steady = periodNs_ >= kMinPeriodNs && periodNs_ <= kMaxPeriodNs;
  expectedRunNs_.store(steady ? now + periodNs_ : 0, std::memory_order_relaxed);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = job;
    context_ = context;
    count_ = count;
    chunk_ = chunk > 0 ? chunk : 1;
    next_.store(0, std::memory_order_relaxed);
    running_ = 0;
    open_ = true;
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  Drain(0);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    open_ = false;  // every chunk is taken; only the workers that joined can still be busy
  }
  // A worker still busy is at most one chunk from done: wait for it briefly without sleeping,
  // since waking from a condition variable can take longer than the chunk itself.
  const auto spinUntil = Clock::now() + std::chrono::microseconds(200);
  while (running_.load(std::memory_order_acquire) != 0 && Clock::now() < spinUntil) {
    std::this_thread::yield();
  }
  std::unique_lock<std::mutex> lock(mutex_);
  finished_.wait(lock, [this] { return running_.load(std::memory_order_acquire) == 0; });
}

bool CrowdWorkers::WaitForJob(std::unique_lock<std::mutex>& lock, uint64_t seen) {
  for (;;) {
    if (stopping_) return false;
    if (generation_.load(std::memory_order_relaxed) != seen) return true;
    const int64_t expected = expectedRunNs_.load(std::memory_order_relaxed);
    const int64_t now = NowNs();
    if (expected == 0 || now > expected + kLingerNs) {
      wake_.wait(lock);  // no job expected soon: sleep until Run() or the next prediction
      continue;
    }
    if (now < expected - kLeadNs) {
      wake_.wait_until(lock, Clock::time_point(std::chrono::nanoseconds(expected - kLeadNs)));
      continue;
    }
    // The job is due: wait for it awake, without the lock, for a bounded time.
    lock.unlock();
    while (generation_.load(std::memory_order_acquire) == seen && !stopping_ &&
           NowNs() <= expected + kLingerNs) {
      std::this_thread::yield();
    }
    lock.lock();
    if (!stopping_ && generation_.load(std::memory_order_relaxed) == seen &&
        expectedRunNs_.load(std::memory_order_relaxed) == expected) {
      wake_.wait(lock);  // the prediction missed: sleep until the job really comes
    }
  }
}

void CrowdWorkers::WorkerLoop(int thread) {
  uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      if (!WaitForJob(lock, seen)) return;
      seen = generation_.load(std::memory_order_relaxed);
      if (!open_) continue;  // woke too late: the caller has finished this job alone
      running_.fetch_add(1, std::memory_order_relaxed);
    }
    // The job fields were written under the mutex before generation_ changed, and the next job
    // cannot rewrite them until this worker has left (running_ > 0), so reading them is safe.
    Drain(thread);
    bool last = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      last = running_.fetch_sub(1, std::memory_order_acq_rel) == 1;
    }
    if (last) finished_.notify_one();
  }
}

}  // namespace engine
