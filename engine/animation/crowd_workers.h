#pragma once
// CrowdWorkers: a small persistent pool of threads that share one job, split into chunks.
//
// A pool of T threads is the calling thread plus T - 1 std::threads started once, at
// construction, and parked on a condition variable between jobs. Run() publishes a job (a plain
// function pointer and a context pointer, so nothing is allocated), wakes the workers, and then
// every participant, the caller included, takes chunks of [0, count) from one atomic counter until
// none are left. A worker joins a job only while it is open: once the caller has found no chunk
// left it closes the job and waits only for the workers that joined, so a worker that the system
// schedules late (a busy machine) never delays the frame; the caller simply does more chunks.
// A worker that joined is at most one chunk from done, so the caller waits for it spinning (at
// most 200 us) before it sleeps: waking from a condition variable can take longer than a chunk.
// A sleeping worker can be slow to start, too (docs/crowds.md has the figures). Jobs of a game
// loop come at a steady rate, so the pool predicts the next one from the last intervals; workers
// sleep until 2 ms before it and then wait awake, yielding, until it comes or 2 ms after it is
// due, which costs the second core that wait and nothing when jobs are irregular.
// Taking chunks rather than fixed halves keeps both cores busy when one of them is also serving
// other processes. A participant
// index in [0, T) is passed to the job so it can use per-thread scratch. A job of one chunk runs
// on the caller alone.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace engine {

class CrowdWorkers {
 public:
  // begin/end: a chunk of the job's items; thread: the participant index, 0 for the caller.
  using Job = void (*)(void* context, size_t begin, size_t end, int thread);

  // threads < 1 counts as 1 (everything runs on the caller).
  explicit CrowdWorkers(int threads);
  ~CrowdWorkers();
  CrowdWorkers(const CrowdWorkers&) = delete;
  CrowdWorkers& operator=(const CrowdWorkers&) = delete;

  int ThreadCount() const { return static_cast<int>(workers_.size()) + 1; }

  // Runs `job` over [0, count) in chunks of `chunk` items on every thread and waits for it. Not
  // reentrant: one Run() at a time, from one thread.
  void Run(Job job, void* context, size_t count, size_t chunk);

 private:
  void WorkerLoop(int thread);
  // With the mutex held: waits (sleeping, or awake when a job is due) until a job newer than
  // `seen` is published (true) or the pool stops (false).
  bool WaitForJob(std::unique_lock<std::mutex>& lock, uint64_t seen);
  void Drain(int thread);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable finished_;
  // Bumped once per Run() (under the mutex); workers start when it changes. Atomic so that a
  // worker waiting awake for an expected job can watch it without the lock.
  std::atomic<uint64_t> generation_{0};
  // When the next Run() is expected (steady_clock nanoseconds, 0: not known), from the interval
  // between the last ones. A worker sleeps until shortly before it and then waits awake.
  std::atomic<int64_t> expectedRunNs_{0};
  int64_t lastRunNs_ = 0, periodNs_ = 0;  // the caller's own bookkeeping for expectedRunNs_
  std::atomic<int> running_{0};        // workers that joined the current job and have not finished
  bool open_ = false;                  // whether a worker may still join the current job
  std::atomic<bool> stopping_{false};  // atomic so a worker waiting awake sees it at once

  Job job_ = nullptr;
  void* context_ = nullptr;
  size_t count_ = 0;
  size_t chunk_ = 1;
  std::atomic<size_t> next_{0};
};

}  // namespace engine
