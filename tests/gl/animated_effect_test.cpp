// The animated-model effect: GPU bone-palette skinning agrees with the CPU reference skinning
// drawn through the static effect, on a synthetic chain of more bones than shader model 2.0's 58
// and than 200, on both headless backends.

#include <gtest/gtest.h>

#include <memory>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/animation/animated_model.h"
#include "engine/animation/cpu_skinning.h"
#include "engine/content/palette_limit.h"
#include "engine/graphics/animated_model_effect.h"
#include "engine/graphics/camera.h"
#include "engine/graphics/gl.h"
#include "engine/graphics/gpu_model.h"
#include "engine/graphics/graphics_device.h"
#include "engine/graphics/mesh_buffer.h"
#include "engine/graphics/static_model_effect.h"
#include "support/allocation_counter.h"
#include "support/headless_device.h"
#include "support/image_compare.h"
#include "support/synthetic_models.h"

namespace {

constexpr int kWidth = 320, kHeight = 240;

struct Scene {
  engine::Camera camera;
  engine::SceneLights lights;
};

Scene MakeScene(const engine::ModelData& model) {
  Scene scene;
  scene.camera.position = glm::vec3(-0.3f, 0.5f, 5.0f);
  scene.camera.target = glm::vec3(-0.6f, 0.35f, 0.0f);
  scene.camera.aspect = static_cast<float>(kWidth) / kHeight;
  scene.lights.ambient = glm::vec3(0.2f);
  scene.lights.lights[0] = {glm::vec3(3.0f, 5.0f, 4.0f), glm::vec3(0.9f, 0.85f, 0.7f)};
  scene.lights.lights[1] = {glm::vec3(-4.0f, 1.0f, 2.0f), glm::vec3(0.3f, 0.35f, 0.6f)};
  return scene;
}

void ClearFrame(engine::GraphicsDevice& device) {
  device.BeginFrame();
  glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
}

engine::Image RenderGpu(engine::GraphicsDevice& device, const engine::ModelData& model,
                        const std::vector<glm::mat4>& palette, const Scene& scene) {
  engine::AnimatedModelEffect effect;
  engine::GpuModel gpuModel(model, "chain");
  ClearFrame(device);
  effect.SetView(scene.camera.View());
  effect.SetProjection(scene.camera.Projection());
  effect.SetWorld(glm::mat4(1.0f));
  effect.SetBonePalette(palette.data(), palette.size());
  effect.SetLights(scene.lights, scene.camera.position);
  gpuModel.Draw(effect);
  EXPECT_EQ(effect.UploadCount(), 1u);
  EXPECT_EQ(engine::GlErrorString(), "");
  return device.ReadPixels();
}

engine::Image RenderCpu(engine::GraphicsDevice& device, const engine::ModelData& model,
                        const std::vector<glm::mat4>& palette, const Scene& scene) {
  std::vector<glm::vec3> positions(model.vertices.size()), normals(model.vertices.size());
  engine::SkinVertices(model.vertices.data(), model.vertices.size(), palette.data(), palette.size(),
                       positions.data(), normals.data());
  std::vector<engine::SkinnedVertex> skinned = model.vertices;
  for (size_t i = 0; i < skinned.size(); ++i) {
    skinned[i].position = positions[i];
    skinned[i].normal = normals[i];
  }
  engine::StaticModelEffect effect;
  engine::MeshBuffer mesh(skinned, model.indices);
  ClearFrame(device);
  effect.Begin(scene.camera, scene.lights);
  effect.SetWorld(glm::mat4(1.0f));
  const engine::LightMaterial& material = model.materials[0];
  effect.Lighting().SetMaterial(material);
  effect.Lighting().SetTexture(nullptr, glm::vec2(1.0f));
  mesh.Bind();
  for (const auto& part : model.parts)
    mesh.DrawRange(part.firstIndex, part.indexCount, part.firstVertex);
  EXPECT_EQ(engine::GlErrorString(), "");
  return device.ReadPixels();
}

class AnimatedEffect : public ::testing::TestWithParam<engine::Backend> {
 protected:
  std::unique_ptr<engine::GraphicsDevice> MakeDevice() {
    return testing_support::MakeHeadlessDevice(GetParam(), kWidth, kHeight);
  }
};

TEST_P(AnimatedEffect, ChainOf240BonesMatchesCpuSkinning) {
  constexpr int kBones = 240;
  static_assert(kBones <= engine::kMaxPaletteBones);
  const auto model =
      testing_support::MakeChainTube(kBones, 0.02f, 0.15f, glm::vec4(0.3f, 0.7f, 0.9f, 1.0f));
  const auto pose = testing_support::CurlPose(model, 6.2831853f * 0.85f / kBones, 0.006f);
  const auto palette = testing_support::PaletteFor(model, pose);
  const Scene scene = MakeScene(model);
  auto device = MakeDevice();
  const engine::Image gpu = RenderGpu(*device, model, palette, scene);
  const engine::Image cpu = RenderCpu(*device, model, palette, scene);
  const std::string backend = engine::BackendName(GetParam());
  engine::SavePng(gpu, testing_support::TestOutputPath("chain240_gpu_" + backend + ".png"));
  engine::SavePng(cpu, testing_support::TestOutputPath("chain240_cpu_" + backend + ".png"));

  // The curled tube covers a good part of the frame, and the last bones moved: the top of the
  // straight bind-pose tube (x = 0, y = 4.8 m) is far from the curled one.
  EXPECT_GT(testing_support::CoveredFraction(gpu), 0.05);
  const testing_support::Tolerance tolerance{24, 0.005};
  const auto result = testing_support::CompareImages(gpu, cpu, tolerance);
  EXPECT_TRUE(result.Passed(tolerance))
      << result.differentFraction * 100.0 << "% of pixels differ between GPU and CPU skinning";
  EXPECT_EQ(testing_support::CheckGolden(gpu, "chain240_curl"), "");

  const std::vector<glm::mat4> bindPalette(kBones, glm::mat4(1.0f));
  const engine::Image bind = RenderGpu(*device, model, bindPalette, scene);
  const auto bindResult = testing_support::CompareImages(gpu, bind, tolerance);
  EXPECT_GT(bindResult.differentFraction, 0.05) << "the palette did not move the mesh";
}

// A frame stages several palettes and uploads them once; each draw picks one by its first bone
// and shows what drawing with that palette alone shows.
TEST_P(AnimatedEffect, StagedPalettesUploadOnceAndDrawAsEachAlone) {
  constexpr int kBones = 60;
  const auto model =
      testing_support::MakeChainTube(kBones, 0.02f, 0.15f, glm::vec4(0.3f, 0.7f, 0.9f, 1.0f));
  const auto curled = testing_support::PaletteFor(
      model, testing_support::CurlPose(model, 6.2831853f * 0.8f / kBones, 0.006f));
  const auto uncurled = testing_support::PaletteFor(
      model, testing_support::CurlPose(model, -6.2831853f * 0.5f / kBones, 0.004f));
  const Scene scene = MakeScene(model);
  auto device = MakeDevice();
  const engine::Image curledAlone = RenderGpu(*device, model, curled, scene);
  const engine::Image uncurledAlone = RenderGpu(*device, model, uncurled, scene);

  engine::AnimatedModelEffect effect;
  engine::GpuModel gpuModel(model, "chain");
  effect.BeginPalettes();
  const int first = effect.StagePalette(curled.data(), curled.size());
  const int second = effect.StagePalette(uncurled.data(), uncurled.size());
  effect.UploadPalettes();
  EXPECT_EQ(first, 0);
  EXPECT_EQ(second, kBones);
  effect.SetView(scene.camera.View());
  effect.SetProjection(scene.camera.Projection());
  effect.SetWorld(glm::mat4(1.0f));
  effect.SetLights(scene.lights, scene.camera.position);
  engine::Image staged[2];
  for (int pass = 0; pass < 2; ++pass) {
    ClearFrame(*device);
    effect.UsePalette(pass == 0 ? second : first);
    gpuModel.Draw(effect);
    staged[pass] = device->ReadPixels();
  }
  EXPECT_EQ(effect.UploadCount(), 1u);
  const testing_support::Tolerance exact{0, 0.0};
  EXPECT_TRUE(testing_support::CompareImages(staged[0], uncurledAlone, exact).Passed(exact));
  EXPECT_TRUE(testing_support::CompareImages(staged[1], curledAlone, exact).Passed(exact));
  const testing_support::Tolerance tolerance{24, 0.005};
  EXPECT_GT(testing_support::CompareImages(curledAlone, uncurledAlone, tolerance).differentFraction,
            0.02)
      << "the two palettes draw alike, so the test cannot tell them apart";

  const std::vector<glm::mat4> full(engine::kMaxPaletteBones, glm::mat4(1.0f));
  effect.BeginPalettes();
  for (int i = 0; i < engine::AnimatedModelEffect::kMaxStagedPalettes; ++i) {
    effect.StagePalette(full.data(), full.size());
  }
  EXPECT_THROW(effect.StagePalette(full.data(), 1), std::length_error);
}

// The per-frame path of a character, as the game runs it: update the AnimatedModel (a custom
// transform bends the chain), stage its palette, upload once, then draw it in two passes. After a
// first frame (which may size the driver's buffers) it allocates nothing on the C++ heap.
TEST_P(AnimatedEffect, FrameOfUpdateStageAndDrawAllocatesNothing) {
  constexpr int kBones = 40;
  auto model = std::make_shared<const engine::ModelData>(
      testing_support::MakeChainTube(kBones, 0.02f, 0.15f, glm::vec4(0.3f, 0.7f, 0.9f, 1.0f)));
  const Scene scene = MakeScene(*model);
  auto device = MakeDevice();
  engine::AnimatedModel character(nullptr);
  character.Load(model);
  engine::AnimatedModelEffect effect;
  engine::GpuModel gpuModel(*model, "chain");
  effect.SetView(scene.camera.View());
  effect.SetProjection(scene.camera.Projection());
  effect.SetLights(scene.lights, scene.camera.position);
  engine::GameTime step;
  step.elapsed = 1.0 / 60.0;
  const auto frame = [&](int index) {
    const glm::mat4 bend =
        glm::rotate(glm::mat4(1.0f), 0.002f * float(index % 30), glm::vec3(1.0f, 0.0f, 0.0f));
    for (int bone = 1; bone < kBones; ++bone) character.SetBoneTransform(bone, bend);
    character.Update(step);
    effect.BeginPalettes();
    const int palette = effect.StagePalette(engine::RowsOf(character.AffinePalette().data()),
                                            character.BoneCount());
    effect.UploadPalettes();
    for (int pass = 0; pass < 2; ++pass) {
      ClearFrame(*device);
      effect.SetWorld(glm::mat4(1.0f));
      effect.UsePalette(palette);
      gpuModel.Draw(effect);
    }
  };
  frame(0);
  glFinish();
  long allocations = 0;
  {
    testing_support::AllocationCounter counter;
    for (int index = 1; index <= 60; ++index) frame(index);
    glFinish();
    allocations = counter.Count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(effect.UploadCount(), 61u);
  // It drew: the chain covers part of the frame.
  const engine::Image image = device->ReadPixels();
  const engine::Image empty = [&] {
    ClearFrame(*device);
    return device->ReadPixels();
  }();
  const testing_support::Tolerance tolerance{24, 0.005};
  EXPECT_GT(testing_support::CompareImages(image, empty, tolerance).differentFraction, 0.01);
}

TEST_P(AnimatedEffect, PaletteOverTheLimitIsRefused) {
  auto device = MakeDevice();
  engine::AnimatedModelEffect effect;
  const std::vector<glm::mat4> tooMany(engine::kMaxPaletteBones + 1, glm::mat4(1.0f));
  EXPECT_THROW(effect.SetBonePalette(tooMany.data(), tooMany.size()), std::length_error);
}

INSTANTIATE_TEST_SUITE_P(Headless, AnimatedEffect, testing_support::HeadlessBackends(),
                         testing_support::BackendParamName);

}  // namespace

namespace {

// A real compile error is reported with the shader file and line it came from. The extra define
// breaks the first line of lighting.glsl that uses vec3.
TEST(ShaderProgram, CompileErrorNamesFileAndLine) {
  engine::DeviceSettings settings;
  settings.headless = true;
  settings.width = settings.height = 8;
  auto device = engine::GraphicsDevice::Create(settings);
  try {
    engine::ShaderProgram program("static_model.vert", "static_model.frag",
                                  {"ambientLightColor 1.0 +"});
    FAIL() << "expected a compile error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("lighting.glsl:"), std::string::npos) << error.what();
  }
}

}  // namespace
