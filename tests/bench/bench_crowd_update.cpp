// The CPU cost of one 60 Hz crowd update: N robot.glb characters (mixed clips, independent phases
// and speeds) advanced and posed into one contiguous palette buffer, on 1 and 2 threads, in one
// run. Reports ms per frame (wall clock) and ns per joint (wall time / (N * bones)); the CPU
// column is the whole process's CPU time, so CPU time close to the 1-thread figure on 2 threads
// means the split costs little, while the wall time shows the speed-up the machine allowed.
//
// BM_CrowdSpeedup reports the 2-thread speed-up from interleaved 1- and 2-thread updates, and
// BM_WorkerWake how late a parked worker joins a job.
//
// robot.glb is compiled through the content pipeline from the shared test assets, then written
// and read back as the runtime loads it; without the assets every benchmark is skipped with a
// message.

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <benchmark/benchmark.h>
#include <glm/gtc/matrix_transform.hpp>

#include "engine/animation/crowd.h"
#include "engine/animation/crowd_workers.h"
#if __has_include("tools/pipeline/pipeline.h")
#include "engine/content/model_reader.h"
#include "tools/pipeline/model_writer.h"
#include "tools/pipeline/pipeline.h"
#define WALKER_BENCH_HAS_PIPELINE 1
#endif

namespace {

std::shared_ptr<const engine::ModelData> Robot(std::string* error) {
#ifndef WALKER_BENCH_HAS_PIPELINE
  *error = "the content pipeline is not built";
  return nullptr;
#else
  static std::shared_ptr<const engine::ModelData> robot;
  static std::string failure;
  if (!robot && failure.empty()) {
    const std::string path = std::string(WALKER_SHARED_ASSETS) + "/robot.glb";
    if (!std::filesystem::exists(path)) {
      failure = "shared test asset missing: " + path;
    } else {
      // Written and read back, so the clips are what the runtime loads (quantised keys).
      const std::vector<uint8_t> bytes = pipeline::WriteModel(pipeline::CompileModel(path));
      robot = std::make_shared<engine::ModelData>(
          engine::ReadModel(bytes.data(), bytes.size(), "robot.model"));
    }
  }
  *error = failure;
  return robot;
#endif
}

// robot.glb, or nullptr with the benchmark marked skipped and the reason given.
std::shared_ptr<const engine::ModelData> RobotOrSkip(benchmark::State& state) {
  std::string error;
  auto robot = Robot(&error);
  if (!robot) state.SkipWithError(error.c_str());
  return robot;
}

// Sleeps for `gap` (nothing for 0) outside the benchmark's timing: the process sits idle, as a
// game does between frames.
void IdleFor(benchmark::State& state, std::chrono::microseconds gap) {
  if (gap.count() == 0) return;
  state.PauseTiming();
  std::this_thread::sleep_for(gap);
  state.ResumeTiming();
}

// `count` robots on every clip in turn, each at its own phase and a speed between 0.8 and 1.2,
// in rows of 100.
void FillCrowd(engine::Crowd& crowd, size_t count) {
  const int clips = crowd.ClipCount();
  for (size_t i = 0; i < count; ++i) {
    const glm::mat4 world =
        glm::translate(glm::mat4(1.0f), glm::vec3(float(i % 100) * 2.0f, 0, float(i / 100) * 2.0f));
    crowd.Add(static_cast<int>(i % clips), 0.0137f * i, 0.8f + 0.4f * ((i * 37) % 101) / 100.0f,
              world);
  }
}

void BM_CrowdUpdate(benchmark::State& state) {
  auto robot = RobotOrSkip(state);
  if (!robot) return;
  const size_t count = static_cast<size_t>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  engine::Crowd crowd(robot, count);
  FillCrowd(crowd, count);
  engine::CrowdWorkers workers(threads);
  crowd.Update(1.0f / 60.0f, &workers);  // sizes the per-thread scratch
  for (auto _ : state) {
    crowd.Update(1.0f / 60.0f, &workers);
    benchmark::DoNotOptimize(crowd.Palettes());
    benchmark::ClobberMemory();
  }
  const double joints = static_cast<double>(count * crowd.BoneCount());
  state.counters["bones"] = static_cast<double>(crowd.BoneCount());
  state.counters["bytes_per_instance"] = static_cast<double>(crowd.BytesPerInstance());
  // Per-iteration figures from wall time (this benchmark runs on real time).
  state.counters["ms_per_frame"] = benchmark::Counter(
      1e-3, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["ns_per_joint"] = benchmark::Counter(
      1e-9 * joints, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// The 2-thread speed-up in one measurement: every iteration runs the same frame once on one
// thread and once on two, interleaved, so both see the same machine and the same cache state.
// Two identical crowds advance in step, so each update does the same work. With gap_us > 0 the
// process sits idle that long before each update, as a game waits for the display between
// frames; the counters then give the speed-up a game would see (times exclude the gaps).
void BM_CrowdSpeedup(benchmark::State& state) {
  auto robot = RobotOrSkip(state);
  if (!robot) return;
  const size_t count = static_cast<size_t>(state.range(0));
  const auto gap = std::chrono::microseconds(state.range(1));
  engine::Crowd single(robot, count), dual(robot, count);
  FillCrowd(single, count);
  FillCrowd(dual, count);
  engine::CrowdWorkers one(1), two(2);
  single.Update(1.0f / 60.0f, &one);
  dual.Update(1.0f / 60.0f, &two);
  using Clock = std::chrono::steady_clock;
  double oneSeconds = 0.0, twoSeconds = 0.0;
  for (auto _ : state) {
    IdleFor(state, gap);
    const auto start = Clock::now();
    single.Update(1.0f / 60.0f, &one);
    const auto middle = Clock::now();
    IdleFor(state, gap);
    const auto resumed = Clock::now();
    dual.Update(1.0f / 60.0f, &two);
    const auto end = Clock::now();
    benchmark::DoNotOptimize(single.Palettes());
    benchmark::DoNotOptimize(dual.Palettes());
    benchmark::ClobberMemory();
    oneSeconds += std::chrono::duration<double>(middle - start).count();
    twoSeconds += std::chrono::duration<double>(end - resumed).count();
  }
  const double frames = static_cast<double>(state.iterations());
  state.counters["ms_1_thread"] = 1e3 * oneSeconds / frames;
  state.counters["ms_2_threads"] = 1e3 * twoSeconds / frames;
  state.counters["speedup"] = twoSeconds > 0.0 ? oneSeconds / twoSeconds : 0.0;
}

BENCHMARK(BM_CrowdSpeedup)
    ->ArgNames({"N", "gap_us"})
    ->Args({1000, 0})
    ->Args({10000, 0})
    ->Args({1000, 16000})
    ->Args({10000, 16000})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// How long a parked worker takes to start on a job, after the pool sat idle for gap_us: the part
// of a frame's 2-thread time that the second core cannot help with. Each job is 50 chunks of
// 20 us of spinning; the counters are the median and 90th percentile of the worker's start delay
// (a worker that never joined counts as late as the whole job) and the share of jobs it joined.
struct WakeProbe {
  std::chrono::steady_clock::time_point start;
  double workerStartUs = -1.0;
};

void SpinChunk(void* context, size_t, size_t, int thread) {
  auto* probe = static_cast<WakeProbe*>(context);
  const auto now = std::chrono::steady_clock::now();
  if (thread == 1 && probe->workerStartUs < 0.0) {
    probe->workerStartUs = std::chrono::duration<double, std::micro>(now - probe->start).count();
  }
  while (std::chrono::steady_clock::now() - now < std::chrono::microseconds(20)) {
  }
}

void BM_WorkerWake(benchmark::State& state) {
  const auto gap = std::chrono::microseconds(state.range(0));
  engine::CrowdWorkers workers(2);
  std::vector<double> delays;
  delays.reserve(1024);
  size_t joined = 0;
  for (auto _ : state) {
    IdleFor(state, gap);
    WakeProbe probe;
    probe.start = std::chrono::steady_clock::now();
    workers.Run(&SpinChunk, &probe, 50, 1);
    const double jobUs =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - probe.start)
            .count();
    // A worker that never joined was at least as late as the whole job.
    if (probe.workerStartUs >= 0.0) {
      delays.push_back(probe.workerStartUs);
      ++joined;
    } else {
      delays.push_back(jobUs);
    }
  }
  if (delays.empty()) return;
  std::sort(delays.begin(), delays.end());
  state.counters["start_us_median"] = delays[delays.size() / 2];
  state.counters["start_us_p90"] = delays[delays.size() * 9 / 10];
  state.counters["joined_fraction"] = static_cast<double>(joined) / delays.size();
}

BENCHMARK(BM_WorkerWake)
    ->ArgName("gap_us")
    ->Arg(0)
    ->Arg(1400)
    ->Arg(16000)
    ->Iterations(200)
    ->Unit(benchmark::kMillisecond);

BENCHMARK(BM_CrowdUpdate)
    ->ArgNames({"N", "threads"})
    ->Args({1000, 1})
    ->Args({1000, 2})
    ->Args({10000, 1})
    ->Args({10000, 2})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
