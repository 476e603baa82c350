// Loading robot.glb's compiled .model through the ContentManager, against reading the same .glb
// with tinygltf: LoadBinaryFromFile alone (JSON parse and buffer load), and the importer's parse
// plus decode of every accessor into plain arrays (what a runtime without the pipeline would
// need at least); the whole offline compile is listed for reference. At the end it prints how
// many times faster the compiled load is, by wall and CPU time (fastest repetition of each). Skips
// when ../shared/assets is absent.
//
//   build/bin/bench_content_load --benchmark_repetitions=5
#include <benchmark/benchmark.h>
#include <tiny_gltf.h>

#include <cstdio>
#include <filesystem>
#include <map>

#include "engine/content/content_manager.h"
#include "tools/pipeline/gltf_importer.h"
#include "tools/pipeline/pipeline.h"

namespace {

const std::string kSource = std::string(WALKER_SHARED_ASSETS) + "/robot.glb";

// Compiles robot.glb once into a private temporary folder and returns that folder.
const std::string& CompiledRoot() {
  static const std::string root = [] {
    std::filesystem::path dir = std::filesystem::temp_directory_path() / "walker-bench-content";
    std::filesystem::create_directories(dir);
    pipeline::BuildModelFile(kSource, (dir / "robot.model").string());
    return dir.string();
  }();
  return root;
}

bool HaveSource(benchmark::State& state) {
  if (std::filesystem::exists(kSource)) return true;
  state.SkipWithError(
      ("shared test models not found at " + std::string(WALKER_SHARED_ASSETS)).c_str());
  return false;
}

void BM_ContentManagerLoad(benchmark::State& state) {
  if (!HaveSource(state)) return;
  const std::string& root = CompiledRoot();
  for (auto _ : state) {
    engine::ContentManager content(root);
    auto model = content.Load<engine::ModelData>("robot");
    benchmark::DoNotOptimize(model.get());
  }
  state.SetBytesProcessed(int64_t(state.iterations()) *
                          int64_t(std::filesystem::file_size(root + "/robot.model")));
}

void BM_TinyGltfLoadBinary(benchmark::State& state) {
  if (!HaveSource(state)) return;
  for (auto _ : state) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    bool ok = loader.LoadBinaryFromFile(&model, &err, &warn, kSource);
    benchmark::DoNotOptimize(ok);
  }
  state.SetBytesProcessed(int64_t(state.iterations()) *
                          int64_t(std::filesystem::file_size(kSource)));
}

void BM_TinyGltfParseAndDecode(benchmark::State& state) {
  if (!HaveSource(state)) return;
  for (auto _ : state) {
    pipeline::RawScene scene = pipeline::ImportGltf(kSource);
    benchmark::DoNotOptimize(scene.meshes.data());
  }
}

void BM_PipelineCompile(benchmark::State& state) {
  if (!HaveSource(state)) return;
  for (auto _ : state) {
    engine::ModelData model = pipeline::CompileModel(kSource);
    benchmark::DoNotOptimize(model.vertices.data());
  }
}

BENCHMARK(BM_ContentManagerLoad)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TinyGltfLoadBinary)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TinyGltfParseAndDecode)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PipelineCompile)->Unit(benchmark::kMillisecond);

// Prints the usual table, then the speed-up of the compiled load over each tinygltf reference.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  // Keeps the fastest repetition of each benchmark: on a busy machine the minimum is the
  // steadiest estimate of the work itself.
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.error_occurred || run.iterations == 0 || run.run_type != Run::RT_Iteration) continue;
      auto& best = times_[run.run_name.function_name];
      const double wall = run.GetAdjustedRealTime(), cpu = run.GetAdjustedCPUTime();
      if (best.first == 0 || wall < best.first) best.first = wall;
      if (best.second == 0 || cpu < best.second) best.second = cpu;
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void PrintRatios() const {
    auto load = times_.find("BM_ContentManagerLoad");
    if (load == times_.end() || load->second.first <= 0 || load->second.second <= 0) return;
    for (const char* reference : {"BM_TinyGltfLoadBinary", "BM_TinyGltfParseAndDecode"}) {
      auto other = times_.find(reference);
      if (other == times_.end()) continue;
      std::printf("compiled .model load vs %s: %.1fx faster (wall), %.1fx (CPU); goal 20x\n",
                  reference, other->second.first / load->second.first,
                  other->second.second / load->second.second);
    }
  }

 private:
  std::map<std::string, std::pair<double, double>> times_;  // wall, CPU
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.PrintRatios();
  benchmark::Shutdown();
  return 0;
}
