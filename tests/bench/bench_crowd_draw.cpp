// The GPU cost of drawing a crowd of robot.glb characters at 1280x720 through headless EGL (Mesa's
// llvmpipe on a machine without a GPU), in one run:
//   BM_CrowdDraw/instanced   one InstancedModelEffect draw per mesh part for the whole crowd;
//   BM_CrowdDraw/each        one AnimatedModelEffect palette upload and draw per character;
//   BM_VertexStage           the instanced skinning vertex shader ("skinned": each part with its
//                            skin variant; "four_bones": every part with the four-bone blend)
//                            against the same shader compiled PASS_THROUGH (no palette blend), on
//                            the same instances and vertices, with the rasterizer discarding
//                            everything so only vertex work counts;
//   BM_FullFrame             the same three with pixels drawn.
// Each iteration clears, uploads the crowd's palettes and worlds, draws and waits (glFinish), so
// the time is the frame's. Palettes are posed once (mixed clips and phases); posing is measured
// by bench_crowd_update. Crowd sizes are 10, 50, 100, 200; --crowd_sizes=A,B,... replaces them
// (tools/gpu/crowd_check.sh asks for 10000 on a GPU). The renderer string is printed in the
// context. Without robot.glb every benchmark is skipped with a message.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <glm/gtc/matrix_transform.hpp>

#include "engine/animation/crowd.h"
#include "engine/core/steady_heap.h"
#include "engine/graphics/animated_model_effect.h"
#include "engine/graphics/camera.h"
#include "engine/graphics/gl.h"
#include "engine/graphics/gpu_model.h"
#include "engine/graphics/graphics_device.h"
#include "engine/graphics/instanced_model_effect.h"
#if __has_include("tools/pipeline/pipeline.h")
#include "tools/pipeline/pipeline.h"
#define WALKER_BENCH_HAS_PIPELINE 1
#endif

namespace {

constexpr int kWidth = 1280, kHeight = 720;
constexpr float kSpacing = 3.0f;  // robot.glb is about 4.6 units tall and 2.5 wide

// The device, model and effects, made once for the whole run.
struct Bench {
  std::unique_ptr<engine::GraphicsDevice> device;
  std::shared_ptr<engine::ModelData> model;
  std::unique_ptr<engine::GpuModel> gpu;
  std::unique_ptr<engine::AnimatedModelEffect> single;
  std::unique_ptr<engine::InstancedModelEffect> skinned;
  std::unique_ptr<engine::InstancedModelEffect> fourBones;
  std::unique_ptr<engine::InstancedModelEffect> passThrough;
  std::string error;
};

Bench& Shared() {
  static Bench bench;
  static bool made = false;
  if (made) return bench;
  made = true;
#ifndef WALKER_BENCH_HAS_PIPELINE
  bench.error = "the content pipeline is not built";
#else
  const std::string path = std::string(WALKER_SHARED_ASSETS) + "/robot.glb";
  if (!std::filesystem::exists(path)) {
    bench.error = "shared test asset missing: " + path;
    return bench;
  }
  try {
    engine::DeviceSettings settings;
    settings.backend = engine::Backend::kEgl;
    settings.headless = true;
    settings.width = kWidth;
    settings.height = kHeight;
    bench.device = engine::GraphicsDevice::Create(settings);
    bench.model = std::make_shared<engine::ModelData>(pipeline::CompileModel(path));
    bench.gpu = std::make_unique<engine::GpuModel>(*bench.model, "robot.glb");
    bench.single = std::make_unique<engine::AnimatedModelEffect>();
    bench.skinned = std::make_unique<engine::InstancedModelEffect>();
    bench.fourBones =
        std::make_unique<engine::InstancedModelEffect>(engine::InstancedSkinning::kFourBones);
    bench.passThrough =
        std::make_unique<engine::InstancedModelEffect>(engine::InstancedSkinning::kPassThrough);
  } catch (const std::exception& failure) {
    bench.error = failure.what();
  }
#endif
  return bench;
}

// N robots in a square grid, mixed clips and phases, with a camera that frames them all.
struct Scene {
  std::unique_ptr<engine::Crowd> crowd;
  engine::Camera camera;
  engine::SceneLights lights;
};

Scene MakeScene(const Bench& bench, size_t count) {
  Scene scene;
  scene.crowd = std::make_unique<engine::Crowd>(bench.model, count);
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
  const float half = 0.5f * (columns - 1) * kSpacing;
  for (size_t i = 0; i < count; ++i) {
    const glm::vec3 at((i % columns) * kSpacing - half, 0.0f, (i / columns) * kSpacing - half);
    scene.crowd->Add(static_cast<int>(i % scene.crowd->ClipCount()), 0.173f * i, 1.0f,
                     glm::translate(glm::mat4(1.0f), at));
  }
  scene.crowd->Update(0.0f);
  const float reach = half + kSpacing;
  scene.camera.position = glm::vec3(0.0f, 1.2f * reach + 4.0f, 1.6f * reach + 6.0f);
  scene.camera.target = glm::vec3(0.0f, 1.5f, 0.0f);
  scene.camera.aspect = static_cast<float>(kWidth) / kHeight;
  scene.camera.farPlane = 10.0f * reach + 50.0f;
  scene.lights.ambient = glm::vec3(0.25f);
  scene.lights.lights[0] = {glm::vec3(reach, 2.0f * reach, reach), glm::vec3(0.9f, 0.85f, 0.8f)};
  scene.lights.lights[1] = {glm::vec3(-reach, reach, 0.5f * reach), glm::vec3(0.3f, 0.35f, 0.5f)};
  return scene;
}

void BeginFrame(Bench& bench) {
  bench.device->BeginFrame();
  glClearColor(0.1f, 0.12f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
}

void DrawInstanced(engine::InstancedModelEffect& effect, const Bench& bench, const Scene& scene) {
  effect.SetView(scene.camera.View());
  effect.SetProjection(scene.camera.Projection());
  effect.Apply();
  effect.SetLights(scene.lights, scene.camera.position);
  const engine::Crowd& crowd = *scene.crowd;
  effect.DrawInstances(*bench.gpu, engine::RowsOf(crowd.Palettes()), crowd.BoneCount(),
                       crowd.Worlds(), crowd.Count());
}

void DrawEach(engine::AnimatedModelEffect& effect, const Bench& bench, const Scene& scene) {
  effect.SetView(scene.camera.View());
  effect.SetProjection(scene.camera.Projection());
  const engine::Crowd& crowd = *scene.crowd;
  for (size_t i = 0; i < crowd.Count(); ++i) {
    effect.SetWorld(crowd.World(i));
    effect.SetBonePaletteRows(engine::RowsOf(crowd.Palette(i)), crowd.BoneCount());
    effect.SetLights(scene.lights, scene.camera.position);
    bench.gpu->Draw(effect);
  }
}

enum Mode : int { kInstanced = 0, kEach = 1, kSkinned = 2, kFourBones = 3, kPassThrough = 4 };

void Run(benchmark::State& state, Mode mode, bool discard) {
  Bench& bench = Shared();
  if (!bench.error.empty()) {
    state.SkipWithError(bench.error.c_str());
    return;
  }
  const size_t count = static_cast<size_t>(state.range(0));
  const Scene scene = MakeScene(bench, count);
  size_t vertices = 0;
  for (const engine::MeshPart& part : bench.model->parts) vertices += part.indexCount;
  for (auto _ : state) {
    BeginFrame(bench);
    if (discard) glEnable(GL_RASTERIZER_DISCARD);
    switch (mode) {
      case kInstanced:
      case kSkinned:
        DrawInstanced(*bench.skinned, bench, scene);
        break;
      case kFourBones:
        DrawInstanced(*bench.fourBones, bench, scene);
        break;
      case kPassThrough:
        DrawInstanced(*bench.passThrough, bench, scene);
        break;
      case kEach:
        DrawEach(*bench.single, bench, scene);
        break;
    }
    if (discard) glDisable(GL_RASTERIZER_DISCARD);
    glFinish();
  }
  const std::string error = engine::GlErrorString();
  if (!error.empty()) state.SkipWithError(error.c_str());
  state.counters["fps"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["ms_per_frame"] = benchmark::Counter(
      1e-3, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["indices_per_frame"] = static_cast<double>(vertices * count);
}

std::vector<int64_t> Sizes(int* argc, char** argv) {
  std::vector<int64_t> sizes = {10, 50, 100, 200};
  int kept = 1;
  for (int i = 1; i < *argc; ++i) {
    const std::string arg = argv[i];
    const std::string flag = "--crowd_sizes=";
    if (arg.rfind(flag, 0) != 0) {
      argv[kept++] = argv[i];
      continue;
    }
    sizes.clear();
    const char* text = arg.c_str() + flag.size();
    while (*text) {
      char* end = nullptr;
      const long long value = std::strtoll(text, &end, 10);
      if (end == text || value < 1 || value > 1000000) {
        std::fprintf(stderr, "bench_crowd_draw: bad --crowd_sizes entry in '%s'\n", arg.c_str());
        std::exit(2);
      }
      sizes.push_back(value);
      text = *end == ',' ? end + 1 : end;
    }
  }
  *argc = kept;
  return sizes;
}

}  // namespace

int main(int argc, char** argv) {
  // llvmpipe allocates per draw; without this, figures depended on the benchmarks run before.
  engine::KeepFreedMemoryInProcess();
  const std::vector<int64_t> sizes = Sizes(&argc, argv);
  struct Entry {
    const char* name;
    Mode mode;
    bool discard;
  };
  const Entry entries[] = {{"BM_CrowdDraw/instanced", kInstanced, false},
                           {"BM_CrowdDraw/each", kEach, false},
                           {"BM_VertexStage/skinned", kSkinned, true},
                           {"BM_VertexStage/four_bones", kFourBones, true},
                           {"BM_VertexStage/pass_through", kPassThrough, true},
                           {"BM_FullFrame/skinned", kSkinned, false},
                           {"BM_FullFrame/four_bones", kFourBones, false},
                           {"BM_FullFrame/pass_through", kPassThrough, false}};
  // Sizes outermost, so each instanced figure sits next to its baseline.
  for (int64_t size : sizes) {
    for (const Entry& entry : entries) {
      const bool shaderPair =
          entry.mode == kSkinned || entry.mode == kFourBones || entry.mode == kPassThrough;
      if (shaderPair && size != sizes.back()) continue;  // the shader pair runs at the largest N
      benchmark::RegisterBenchmark(
          entry.name, [entry](benchmark::State& state) { Run(state, entry.mode, entry.discard); })
          ->Arg(size)
          ->ArgName("N")
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  Bench& bench = Shared();
  benchmark::AddCustomContext("renderer", bench.device ? bench.device->Renderer() : bench.error);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
