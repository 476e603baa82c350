// The instanced crowd path draws the same image as one AnimatedModelEffect draw per character, in
// one draw call per mesh part, on both headless backends: a crowd of synthetic chains each bent
// its own way, and, when the shared test assets are present, a crowd of robots animated by Crowd.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "engine/animation/crowd.h"
#include "engine/content/model_reader.h"
#include "engine/content/palette_limit.h"
#include "engine/graphics/affine_rows.h"
#include "engine/graphics/animated_model_effect.h"
#include "engine/graphics/camera.h"
#include "engine/graphics/gl.h"
#include "engine/graphics/gpu_model.h"
#include "engine/graphics/graphics_device.h"
#include "engine/graphics/instanced_model_effect.h"
#include "engine/graphics/mesh_lod.h"
#include "support/headless_device.h"
#include "support/image_compare.h"
#include "support/synthetic_models.h"
#if __has_include("tools/pipeline/pipeline.h")
#include "tools/pipeline/pipeline.h"
#define WALKER_TEST_HAS_PIPELINE 1
#endif

namespace {

constexpr int kWidth = 320, kHeight = 240;

struct CrowdFrame {
  const engine::ModelData* model = nullptr;
  std::vector<glm::mat4> palettes;  // count * bones
  std::vector<glm::mat4> worlds;
  size_t bones = 0;
  engine::Camera camera;
  engine::SceneLights lights;
};

void ClearFrame(engine::GraphicsDevice& device) {
  device.BeginFrame();
  glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
}

engine::Image DrawPerCharacter(engine::GraphicsDevice& device, const CrowdFrame& frame,
                               const engine::GpuModel& gpu) {
  engine::AnimatedModelEffect effect;
  ClearFrame(device);
  effect.SetView(frame.camera.View());
  effect.SetProjection(frame.camera.Projection());
  for (size_t i = 0; i < frame.worlds.size(); ++i) {
    effect.SetWorld(frame.worlds[i]);
    effect.SetBonePalette(frame.palettes.data() + i * frame.bones, frame.bones);
    effect.SetLights(frame.lights, frame.camera.position);
    gpu.Draw(effect);
  }
  EXPECT_EQ(engine::GlErrorString(), "");
  return device.ReadPixels();
}

engine::Image DrawInstanced(
    engine::GraphicsDevice& device, const CrowdFrame& frame, const engine::GpuModel& gpu,
    size_t* drawCalls, engine::InstancedSkinning skinning = engine::InstancedSkinning::kSkinned) {
  engine::InstancedModelEffect effect(skinning);
  ClearFrame(device);
  effect.SetView(frame.camera.View());
  effect.SetProjection(frame.camera.Projection());
  effect.Apply();
  effect.SetLights(frame.lights, frame.camera.position);
  std::vector<glm::vec4> paletteRows(engine::kAffineRowsPerMatrix * frame.palettes.size());
  engine::ToAffineRows(frame.palettes.data(), frame.palettes.size(), paletteRows.data());
  effect.DrawInstances(gpu, paletteRows.data(), frame.bones, frame.worlds.data(),
                       frame.worlds.size());
  *drawCalls = effect.DrawCalls();
  EXPECT_EQ(effect.Uploads(), 1u);
  EXPECT_EQ(engine::GlErrorString(), "");
  return device.ReadPixels();
}

class CrowdInstanced : public ::testing::TestWithParam<engine::Backend> {
 protected:
  std::unique_ptr<engine::GraphicsDevice> MakeDevice() {
    return testing_support::MakeHeadlessDevice(GetParam(), kWidth, kHeight);
  }

  // Draws both ways, saves both, and checks they agree and that the instances differ.
  void ExpectPathsAgree(const CrowdFrame& frame, const std::string& name) {
    auto device = MakeDevice();
    engine::GpuModel gpu(*frame.model, name);
    const engine::Image reference = DrawPerCharacter(*device, frame, gpu);
    size_t drawCalls = 0;
    const engine::Image instanced = DrawInstanced(*device, frame, gpu, &drawCalls);
    const std::string backend = engine::BackendName(GetParam());
    engine::SavePng(reference, testing_support::TestOutputPath(name + "_each_" + backend + ".png"));
    engine::SavePng(instanced,
                    testing_support::TestOutputPath(name + "_instanced_" + backend + ".png"));

    EXPECT_EQ(drawCalls, frame.model->parts.size()) << "one draw call per part for the crowd";
    EXPECT_GT(testing_support::CoveredFraction(instanced), 0.03);
    const testing_support::Tolerance tolerance{24, 0.003};
    const auto result = testing_support::CompareImages(instanced, reference, tolerance);
    EXPECT_TRUE(result.Passed(tolerance))
        << result.differentFraction * 100.0 << "% of pixels differ between the two paths";

    // Each part's narrow skin variant gives the general four-bone blend's image: the weights it
    // leaves out are exactly zero, so only rounding inside the GPU may differ.
    const engine::Image fourBones =
        DrawInstanced(*device, frame, gpu, &drawCalls, engine::InstancedSkinning::kFourBones);
    EXPECT_EQ(drawCalls, frame.model->parts.size());
    const testing_support::Tolerance rounding{2, 0.0005};
    const auto variants = testing_support::CompareImages(instanced, fourBones, rounding);
    EXPECT_TRUE(variants.Passed(rounding))
        << variants.differentFraction * 100.0 << "% of pixels differ from the four-bone blend";

    // The instances' own palettes matter: every instance given instance 0's palette looks
    // different.
    CrowdFrame uniform = frame;
    for (size_t i = 1; i < uniform.worlds.size(); ++i) {
      std::copy(frame.palettes.begin(), frame.palettes.begin() + frame.bones,
                uniform.palettes.begin() + i * frame.bones);
    }
    const engine::Image same = DrawInstanced(*device, uniform, gpu, &drawCalls);
    EXPECT_GT(testing_support::CompareImages(instanced, same, tolerance).differentFraction, 0.01)
        << "gl_InstanceID did not select each instance's palette";
  }
};

TEST_P(CrowdInstanced, ChainCrowdMatchesOneDrawPerCharacter) {
  constexpr int kBones = 40;
  const auto model =
      testing_support::MakeChainTube(kBones, 0.04f, 0.08f, glm::vec4(0.8f, 0.5f, 0.3f, 1.0f));
  CrowdFrame frame;
  frame.model = &model;
  frame.bones = kBones;
  for (int i = 0; i < 6; ++i) {
    const auto pose =
        testing_support::CurlPose(model, (0.01f + 0.012f * i) * (i % 2 ? 1 : -1), 0.01f * i);
    const auto palette = testing_support::PaletteFor(model, pose);
    frame.palettes.insert(frame.palettes.end(), palette.begin(), palette.end());
    frame.worlds.push_back(
        glm::translate(glm::mat4(1.0f), glm::vec3((i % 3 - 1) * 1.1f, 0, -(i / 3) * 1.2f)));
  }
  {
    auto device = MakeDevice();
    const engine::GpuModel gpu(model, "chain");
    EXPECT_EQ(gpu.PartsWithSkinVariant(2), 1u) << "every ring is shared by two bones";
  }
  frame.camera.position = glm::vec3(0.0f, 1.2f, 4.5f);
  frame.camera.target = glm::vec3(0.0f, 0.8f, -0.6f);
  frame.camera.aspect = static_cast<float>(kWidth) / kHeight;
  frame.lights.ambient = glm::vec3(0.2f);
  frame.lights.lights[0] = {glm::vec3(3.0f, 5.0f, 4.0f), glm::vec3(0.9f, 0.85f, 0.7f)};
  frame.lights.lights[1] = {glm::vec3(-4.0f, 1.0f, 2.0f), glm::vec3(0.3f, 0.35f, 0.6f)};
  ExpectPathsAgree(frame, "crowd_chain");
}

TEST_P(CrowdInstanced, RobotCrowdMatchesOneDrawPerCharacter) {
#ifndef WALKER_TEST_HAS_PIPELINE
  GTEST_SKIP() << "the content pipeline is not built";
#else
  const std::string path = std::string(WALKER_SHARED_ASSETS) + "/robot.glb";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared test asset missing: " << path;
  auto model = std::make_shared<engine::ModelData>(pipeline::CompileModel(path));
  engine::Crowd crowd(model);
  for (int i = 0; i < 8; ++i) {
    const glm::mat4 world =
        glm::translate(glm::mat4(1.0f), glm::vec3((i % 4 - 1.5f) * 3.0f, 0, -(i / 4) * 4.0f));
    crowd.Add(i % crowd.ClipCount(), 0.23f * i, 1.0f, world);
  }
  crowd.Update(0.1f);
  CrowdFrame frame;
  frame.model = model.get();
  frame.bones = crowd.BoneCount();
  frame.palettes.resize(crowd.Count() * crowd.BoneCount());
  engine::ToMat4(crowd.Palettes(), frame.palettes.size(), frame.palettes.data());
  frame.worlds.assign(crowd.Worlds(), crowd.Worlds() + crowd.Count());
  {
    auto device = MakeDevice();
    const engine::GpuModel gpu(*model, "robot.glb");
    EXPECT_EQ(gpu.PartsWithSkinVariant(1), 15u) << "rigid parts take the one-bone variant";
    EXPECT_EQ(gpu.PartsWithSkinVariant(4), 4u);
  }
  frame.camera.position = glm::vec3(0.0f, 6.0f, 14.0f);
  frame.camera.target = glm::vec3(0.0f, 2.0f, -2.0f);
  frame.camera.aspect = static_cast<float>(kWidth) / kHeight;
  frame.lights.ambient = glm::vec3(0.25f);
  frame.lights.lights[0] = {glm::vec3(5.0f, 10.0f, 8.0f), glm::vec3(0.9f, 0.85f, 0.8f)};
  frame.lights.lights[1] = {glm::vec3(-6.0f, 3.0f, 4.0f), glm::vec3(0.3f, 0.35f, 0.5f)};
  ExpectPathsAgree(frame, "crowd_robot");
#endif
}

TEST_P(CrowdInstanced, PaletteOverTheLimitIsRefused) {
  auto device = MakeDevice();
  const auto model = testing_support::MakeChainTube(2, 0.1f, 0.05f, glm::vec4(1.0f));
  engine::GpuModel gpu(model, "chain");
  engine::InstancedModelEffect effect;
  const size_t bones = engine::kMaxPaletteBones + 1;
  const std::vector<engine::AffineTransform> palette(bones, engine::AffineIdentity());
  const glm::mat4 world(1.0f);
  EXPECT_THROW(effect.DrawInstances(gpu, engine::RowsOf(palette.data()), bones, &world, 1),
               std::length_error);
  EXPECT_GT(effect.MaxInstancesPerBatch(44), 0u);
}

// A shadow pass and a main pass draw the same frame's instances from one upload.
TEST_P(CrowdInstanced, TwoPassesShareOneUpload) {
  auto device = MakeDevice();
  const auto model = testing_support::MakeChainTube(4, 0.1f, 0.05f, glm::vec4(1.0f));
  engine::GpuModel gpu(model, "chain");
  engine::InstancedModelEffect effect;
  const std::vector<engine::AffineTransform> palettes(3 * 4, engine::AffineIdentity());
  const std::vector<glm::mat4> worlds(3, glm::mat4(1.0f));
  effect.SetInstances(engine::RowsOf(palettes.data()), 4, worlds.data(), worlds.size());
  effect.Apply();
  effect.Draw(gpu);
  effect.Draw(gpu);
  EXPECT_EQ(effect.Uploads(), 1u);
  EXPECT_EQ(effect.DrawCalls(), 2 * model.parts.size());
  EXPECT_EQ(engine::GlErrorString(), "");
}

std::vector<float> ReadDepth() {
  std::vector<float> depth(static_cast<size_t>(kWidth) * kHeight);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, kWidth, kHeight, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  return depth;
}

size_t CountDifferent(const std::vector<float>& a, const std::vector<float>& b) {
  size_t different = 0;
  for (size_t i = 0; i < a.size(); ++i) different += a[i] != b[i];
  return different;
}

// Eight heroes in their bind pose, two rows, each turned its own way, seen from the front.
struct HeroRows {
  std::vector<engine::AffineTransform> palettes;
  std::vector<glm::mat4> worlds;
  engine::Camera camera;
  engine::SceneLights lights;

  size_t bones;

  explicit HeroRows(const engine::ModelData& hero)
      : palettes(8 * hero.skeleton.BoneCount(), engine::AffineIdentity()),
        bones(hero.skeleton.BoneCount()) {
    for (int i = 0; i < 8; ++i) {
      worlds.push_back(glm::rotate(
          glm::translate(glm::mat4(1.0f), glm::vec3((i % 4 - 1.5f) * 0.7f, 0.0f, -(i / 4) * 1.0f)),
          0.6f * i, glm::vec3(0, 1, 0)));
    }
    camera.position = glm::vec3(0.0f, 1.4f, 3.2f);
    camera.target = glm::vec3(0.0f, 0.9f, -0.5f);
    camera.aspect = static_cast<float>(kWidth) / kHeight;
    lights.ambient = glm::vec3(0.25f);
    lights.lights[0] = {glm::vec3(3.0f, 5.0f, 4.0f), glm::vec3(0.9f, 0.85f, 0.8f)};
    lights.lights[1] = {glm::vec3(-4.0f, 2.0f, 3.0f), glm::vec3(0.3f, 0.35f, 0.5f)};
  }

  // The camera and the eight instances, uploaded.
  void SetUp(engine::InstancedModelEffect& effect) const {
    effect.SetView(camera.View());
    effect.SetProjection(camera.Projection());
    effect.SetInstances(engine::RowsOf(palettes.data()), bones, worlds.data(), worlds.size());
  }
};

// A closed part culls its back faces at every level when a pass asks, with the same picture; an
// open part (the chain is a tube without ends) stays two-sided at every level.
TEST_P(CrowdInstanced, ClosedLevelsCullBackFacesWithTheSamePicture) {
  const std::filesystem::path heroPath = std::filesystem::path(WALKER_CONTENT_DIR) / "hero.model";
  if (!std::filesystem::exists(heroPath)) GTEST_SKIP() << "no hero.model at " << heroPath;
  auto device = MakeDevice();
  const auto chain = testing_support::MakeChainTube(4, 0.1f, 0.05f, glm::vec4(1.0f));
  const engine::GpuModel openGpu(chain, "chain", true);
  const engine::ModelData hero = engine::ReadModelFile(heroPath.string());
  const engine::GpuModel gpu(hero, "hero", true);
  for (int lod = 0; lod < engine::kLodLevels; ++lod) {
    EXPECT_EQ(openGpu.PartsCullingBackFacesAtLod(lod), 0u) << "level " << lod;
    EXPECT_EQ(gpu.PartsCullingBackFacesAtLod(lod), hero.parts.size()) << "level " << lod;
  }

  const HeroRows rows(hero);
  engine::InstancedModelEffect effect;
  rows.SetUp(effect);
  const std::string backend = engine::BackendName(GetParam());
  for (int lod = 0; lod < 2; ++lod) {
    engine::Image images[2];
    for (int cull = 0; cull < 2; ++cull) {
      ClearFrame(*device);
      effect.Apply();
      effect.SetLights(rows.lights, rows.camera.position);
      effect.Draw(gpu, 0, rows.worlds.size(), lod, cull == 1);
      GLint culling = 1;
      glGetIntegerv(GL_CULL_FACE, &culling);
      EXPECT_EQ(culling, 0) << "culling is left off for the next draw";
      images[cull] = device->ReadPixels();
    }
    EXPECT_EQ(engine::GlErrorString(), "");
    engine::SavePng(images[1],
                    testing_support::TestOutputPath("crowd_culled_lod" + std::to_string(lod) + "_" +
                                                    backend + ".png"));
    EXPECT_GT(testing_support::CoveredFraction(images[1]), 0.05);
    const testing_support::Tolerance tolerance{8, 0.0005};
    const auto result = testing_support::CompareImages(images[1], images[0], tolerance);
    EXPECT_TRUE(result.Passed(tolerance))
        << "level " << lod << ": " << result.differentFraction * 100.0
        << "% of pixels differ with back faces culled";
  }
}

// A shadow pass's DrawDepth writes the depth the lit Draw writes, texel for texel, and culling a
// closed part's back faces there leaves the nearest surface, so the same depth again.
TEST_P(CrowdInstanced, DepthOnlyDrawWritesTheLitDrawsDepth) {
  const std::filesystem::path heroPath = std::filesystem::path(WALKER_CONTENT_DIR) / "hero.model";
  if (!std::filesystem::exists(heroPath)) GTEST_SKIP() << "no hero.model at " << heroPath;
  auto device = MakeDevice();
  const engine::ModelData hero = engine::ReadModelFile(heroPath.string());
  const engine::GpuModel gpu(hero, "hero", true);
  const HeroRows rows(hero);
  engine::InstancedModelEffect effect;
  rows.SetUp(effect);
  for (int lod = 0; lod < engine::kLodLevels; ++lod) {
    ClearFrame(*device);
    effect.Apply();
    effect.SetLights(rows.lights, rows.camera.position);
    effect.Draw(gpu, 0, rows.worlds.size(), lod);
    const std::vector<float> lit = ReadDepth();
    ClearFrame(*device);
    effect.DrawDepth(gpu, 0, rows.worlds.size(), lod);
    const std::vector<float> depthOnly = ReadDepth();
    ClearFrame(*device);
    effect.DrawDepth(gpu, 0, rows.worlds.size(), lod, true);
    const std::vector<float> culled = ReadDepth();
    EXPECT_EQ(engine::GlErrorString(), "");
    size_t covered = 0;
    for (float d : lit) covered += d < 1.0f;
    EXPECT_GT(covered, lit.size() / 20) << "level " << lod;
    EXPECT_EQ(CountDifferent(lit, depthOnly), 0u) << "level " << lod;
    EXPECT_LE(CountDifferent(lit, culled), lit.size() / 2000) << "level " << lod;
  }
}

INSTANTIATE_TEST_SUITE_P(Headless, CrowdInstanced, testing_support::HeadlessBackends(),
                         testing_support::BackendParamName);

}  // namespace
