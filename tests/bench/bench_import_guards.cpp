// What the import guards cost. BM_NestingGuardVsCompile: the nesting pass over robot.glb's JSON
// chunk against the whole compile of the same file (tinygltf, importer, processor), alternating
// in every iteration so both see the same machine. BM_AssimpChildCost: each Assimp test model
// imported in this process and in the child process (fork, import, encode, pipe, decode),
// alternating likewise; BM_ChildProcessAlone is the fork, pipe and reaping with no work. Counters
// are milliseconds per run and the ratio; run with repetitions and read min and median across them.
// Skips when a model is absent.
//
//   build/bin/bench_import_guards --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "tools/pipeline/assimp_importer.h"
#include "tools/pipeline/isolated_import.h"
#include "tools/pipeline/nesting_guard.h"
#include "tools/pipeline/pipeline.h"

namespace {

using Clock = std::chrono::steady_clock;

double Ms(Clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}

void BM_NestingGuardVsCompile(benchmark::State& state) {
  const std::string source = std::string(WALKER_SHARED_ASSETS) + "/robot.glb";
  std::ifstream in(source, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.empty()) {
    state.SkipWithError(("not found: " + source).c_str());
    return;
  }
  const auto* data = reinterpret_cast<const uint8_t*>(bytes.data());
  double guard = 0.0, compile = 0.0;
  for (auto _ : state) {
    Clock::time_point t0 = Clock::now();
    pipeline::CheckSourceNesting(data, bytes.size(), source);
    Clock::time_point t1 = Clock::now();
    benchmark::DoNotOptimize(pipeline::CompileModel(source));
    Clock::time_point t2 = Clock::now();
    guard += Ms(t1 - t0);
    compile += Ms(t2 - t1);
  }
  const double n = double(state.iterations());
  state.counters["guard_ms"] = guard / n;
  state.counters["compile_ms"] = compile / n;
  state.counters["guard_percent"] = 100.0 * guard / compile;
}
BENCHMARK(BM_NestingGuardVsCompile)->Unit(benchmark::kMillisecond)->UseRealTime();

const char* const kAssimpModels[] = {"X/BCN_Epileptic.X", "X/Testwuson.X",
                                     "FBX/animation_with_skeleton.fbx", "FBX/huesitos.fbx"};

void BM_AssimpChildCost(benchmark::State& state) {
  const std::string path = std::string("/usr/share/assimp/models/") + kAssimpModels[state.range(0)];
  state.SetLabel(kAssimpModels[state.range(0)]);
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("not found: " + path).c_str());
    return;
  }
  pipeline::AssimpImportOptions inProcess, isolated;
  inProcess.isolate = false;
  double direct = 0.0, child = 0.0;
  for (auto _ : state) {
    Clock::time_point t0 = Clock::now();
    benchmark::DoNotOptimize(pipeline::ImportWithAssimp(path, inProcess));
    Clock::time_point t1 = Clock::now();
    benchmark::DoNotOptimize(pipeline::ImportWithAssimp(path, isolated));
    Clock::time_point t2 = Clock::now();
    direct += Ms(t1 - t0);
    child += Ms(t2 - t1);
  }
  const double n = double(state.iterations());
  state.counters["in_process_ms"] = direct / n;
  state.counters["child_ms"] = child / n;
  state.counters["extra_ms"] = (child - direct) / n;
  state.counters["ratio"] = child / direct;
}
BENCHMARK(BM_AssimpChildCost)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime();

// The child process alone: fork, an empty answer through the pipe, reaping.
void BM_ChildProcessAlone(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        pipeline::RunInChildProcess("empty", {}, [] { return std::vector<uint8_t>(1, 0); }));
  }
}
BENCHMARK(BM_ChildProcessAlone)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
