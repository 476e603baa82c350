// Loading a compiled .model through the ContentManager, against reading its source .glb with
// tinygltf: LoadBinaryFromFile alone (JSON parse, buffer load and, through tinygltf's default
// image loader, stb_image decoding every image to RGBA8), and the importer's parse plus decode of
// every accessor into plain arrays (what a runtime without the pipeline would need at least); the
// whole offline compile is listed for reference. Models: every shared asset (robot.glb has no
// images; girl, greenman and its props are textured) and the generated hero. At the end it prints,
// per model, how many times faster the compiled load is, by wall and CPU time (fastest repetition
// of each). BM_ContentManagerLoadMeshCodecs loads the same model written with meshoptimizer's
// vertex and index codecs over its quantised mesh (off by default; counter file_KB: each file's
// size). A
// model whose source is absent (no
// ../shared/assets, or no hero built yet) is skipped.
//
//   build/bin/bench_content_load --benchmark_repetitions=5
#include <benchmark/benchmark.h>
#include <tiny_gltf.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <map>

#include "engine/content/content_manager.h"
#include "tools/pipeline/gltf_importer.h"
#include "tools/pipeline/model_writer.h"
#include "tools/pipeline/pipeline.h"

namespace {

struct BenchModel {
  const char* name;
  std::string source;
  double goal;  // the speed-up over LoadBinaryFromFile the compiled load must reach
};

const std::vector<BenchModel>& Models() {
  static const std::vector<BenchModel> models = {
      {"robot", std::string(WALKER_SHARED_ASSETS) + "/robot.glb", 30.0},
      {"girl", std::string(WALKER_SHARED_ASSETS) + "/girl.glb", 1.0},
      {"greenman", std::string(WALKER_SHARED_ASSETS) + "/greenman.glb", 1.0},
      {"greenman_hat", std::string(WALKER_SHARED_ASSETS) + "/greenman_hat.glb", 1.0},
      {"greenman_shield", std::string(WALKER_SHARED_ASSETS) + "/greenman_shield.glb", 1.0},
      {"greenman_sword", std::string(WALKER_SHARED_ASSETS) + "/greenman_sword.glb", 1.0},
      {"rigged_figure", std::string(WALKER_SHARED_ASSETS) + "/rigged_figure.glb", 1.0},
      {"hero", std::string(WALKER_CONTENT_DIR) + "/src/hero.glb", 1.0},
  };
  return models;
}

// Compiles each source once into a private temporary folder and returns that folder; with
// `meshCodecs`, the mesh streams are compressed by meshoptimizer's codecs (what they cost).
std::string CompiledRoot(const BenchModel& model, bool meshCodecs = false) {
  static const std::filesystem::path dir = [] {
    // The process id keeps benchmark runs at the same time out of each other's files.
    std::filesystem::path d = std::filesystem::temp_directory_path() /
                              ("walker-bench-content-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d / "mesh-codecs");
    return d;
  }();
  static std::map<std::string, bool> built;
  const std::filesystem::path root = meshCodecs ? dir / "mesh-codecs" : dir;
  const std::string file = (root / (std::string(model.name) + ".model")).string();
  if (!built[file]) {
    if (meshCodecs) {
      pipeline::WriteOptions options;
      options.meshCodecs = {true, true};
      pipeline::WriteModelFile(pipeline::WriteModel(pipeline::CompileModel(model.source), options),
                               file);
    } else {
      pipeline::BuildModelFile(model.source, file);
    }
    built[file] = true;
  }
  return root.string();
}

bool HaveSource(benchmark::State& state, const BenchModel& model) {
  if (std::filesystem::exists(model.source)) return true;
  state.SkipWithError(("source not found: " + model.source).c_str());
  return false;
}

void ContentManagerLoad(benchmark::State& state, const BenchModel& m, bool meshCodecs) {
  if (!HaveSource(state, m)) return;
  const std::string root = CompiledRoot(m, meshCodecs);
  for (auto _ : state) {
    engine::ContentManager content(root);
    auto model = content.Load<engine::ModelData>(m.name);
    benchmark::DoNotOptimize(model.get());
  }
  const auto bytes = std::filesystem::file_size(root + "/" + m.name + ".model");
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(bytes));
  state.counters["file_KB"] = double(bytes) / 1000.0;
}

void TinyGltfLoadBinary(benchmark::State& state, const BenchModel& m) {
  if (!HaveSource(state, m)) return;
  for (auto _ : state) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    bool ok = loader.LoadBinaryFromFile(&model, &err, &warn, m.source);
    benchmark::DoNotOptimize(ok);
  }
  state.SetBytesProcessed(int64_t(state.iterations()) *
                          int64_t(std::filesystem::file_size(m.source)));
}

void TinyGltfParseAndDecode(benchmark::State& state, const BenchModel& m) {
  if (!HaveSource(state, m)) return;
  for (auto _ : state) {
    pipeline::RawScene scene = pipeline::ImportGltf(m.source);
    benchmark::DoNotOptimize(scene.meshes.data());
  }
}

void PipelineCompile(benchmark::State& state, const BenchModel& m) {
  if (!HaveSource(state, m)) return;
  for (auto _ : state) {
    engine::ModelData model = pipeline::CompileModel(m.source);
    benchmark::DoNotOptimize(model.vertices.data());
  }
}

void RegisterAll() {
  for (const BenchModel& m : Models()) {
    const std::string suffix = std::string("/") + m.name;
    benchmark::RegisterBenchmark(("BM_ContentManagerLoad" + suffix).c_str(), ContentManagerLoad, m,
                                 false)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_ContentManagerLoadMeshCodecs" + suffix).c_str(),
                                 ContentManagerLoad, m, true)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_TinyGltfLoadBinary" + suffix).c_str(), TinyGltfLoadBinary, m)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_TinyGltfParseAndDecode" + suffix).c_str(),
                                 TinyGltfParseAndDecode, m)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_PipelineCompile" + suffix).c_str(), PipelineCompile, m)
        ->Unit(benchmark::kMillisecond);
  }
}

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
    for (const BenchModel& m : Models()) {
      const std::string suffix = std::string("/") + m.name;
      auto load = times_.find("BM_ContentManagerLoad" + suffix);
      if (load == times_.end() || load->second.first <= 0 || load->second.second <= 0) continue;
      for (const char* reference : {"BM_TinyGltfLoadBinary", "BM_TinyGltfParseAndDecode"}) {
        auto other = times_.find(reference + suffix);
        if (other == times_.end()) continue;
        std::printf(
            "%s: compiled .model load vs %s: %.1fx faster (wall), %.1fx (CPU); goal %.0fx\n",
            m.name, reference, other->second.first / load->second.first,
            other->second.second / load->second.second, m.goal);
      }
    }
  }

 private:
  std::map<std::string, std::pair<double, double>> times_;  // wall, CPU
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RegisterAll();
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.PrintRatios();
  benchmark::Shutdown();
  return 0;
}
