// Foot IK in pictures: the hero standing idle across two steps of different heights, drawn with
// the animated-model effect on both headless backends, once with the feet as animated (one sinks
// into the higher step) and once with FootIk run inside the update (both soles on their steps).
// A test-only scene: two boxes and a floor, and a ground query over them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/animation/animated_model.h"
#include "engine/animation/foot_ik.h"
#include "engine/animation/leg_finder.h"
#include "engine/content/content_manager.h"
#include "engine/graphics/animated_model_effect.h"
#include "engine/graphics/camera.h"
#include "engine/graphics/gl.h"
#include "engine/graphics/gpu_model.h"
#include "engine/graphics/mesh_buffer.h"
#include "engine/graphics/primitives.h"
#include "engine/graphics/static_model_effect.h"
#include "support/headless_device.h"
#include "support/image_compare.h"

namespace {

constexpr int kWidth = 320, kHeight = 240;

struct Step {
  glm::vec3 center, size;
};
// The lower step under the right foot (-x), the higher one 20 cm above it under the left (+x).
const Step kSteps[2] = {{{-0.3f, 0.075f, 0.0f}, {0.6f, 0.15f, 0.9f}},
                        {{0.3f, 0.175f, 0.0f}, {0.6f, 0.35f, 0.9f}}};
constexpr float kStandHeight = 0.15f;  // the hero stands on the lower step

// The highest step top (or the floor at 0) under a point, within the drop.
class StepsGround : public engine::GroundQuery {
 public:
  engine::GroundSample Below(const glm::vec3& point, float maxDrop) const override {
    float height = 0.0f;
    for (const Step& step : kSteps) {
      const glm::vec3 low = step.center - 0.5f * step.size, high = step.center + 0.5f * step.size;
      if (point.x >= low.x && point.x <= high.x && point.z >= low.z && point.z <= high.z &&
          high.y <= point.y) {
        height = std::max(height, high.y);
      }
    }
    engine::GroundSample sample;
    sample.hit = height <= point.y && height >= point.y - maxDrop;
    sample.height = height;
    return sample;
  }
};

bool Exists(const std::string& path) {
  return std::ifstream(path).good();
}

struct Shot {
  engine::Image image;
  glm::vec3 soles[2];
  float ground[2];
};

Shot RenderHeroOnSteps(engine::Backend backend, bool footIk) {
  engine::ContentManager content(WALKER_CONTENT_DIR);
  auto hero = content.Load<engine::ModelData>("hero");
  engine::AnimatedModel model(nullptr);
  model.Load(hero);
  EXPECT_TRUE(model.Play("idle"));
  const glm::mat4 world =
      glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, kStandHeight - hero->boundsMin.y, 0.0f));
  StepsGround ground;
  engine::FootIk ik;
  EXPECT_TRUE(ik.Bind(hero->skeleton, engine::FindLegs(hero->skeleton), hero->boundsMin.y));
  ik.SetGround(&ground);
  ik.SetWorld(world);
  ik.SetEnabled(footIk);
  model.SetPoseSolver(&ik);
  engine::GameTime step;
  step.elapsed = 0.5;
  model.Update(step);

  Shot shot;
  for (int leg = 0; leg < 2; ++leg) {
    shot.soles[leg] = ik.Foot(leg).sole;
    shot.ground[leg] = ik.Foot(leg).ground;
  }
  auto device = testing_support::MakeHeadlessDevice(backend, kWidth, kHeight);
  {
    engine::Camera camera;
    camera.position = glm::vec3(0.45f, 0.8f, 2.0f);
    camera.target = glm::vec3(0.0f, 0.45f, 0.0f);
    camera.aspect = static_cast<float>(kWidth) / kHeight;
    engine::SceneLights lights;
    lights.ambient = glm::vec3(0.3f);
    lights.lights[0] = {glm::vec3(3.0f, 5.0f, 4.0f), glm::vec3(0.85f, 0.8f, 0.7f)};
    lights.lights[1] = {glm::vec3(-4.0f, 2.0f, 1.0f), glm::vec3(0.3f, 0.35f, 0.55f)};

    device->BeginFrame();
    glClearColor(0.55f, 0.65f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    engine::StaticModelEffect boxes;
    boxes.Begin(camera, lights);
    boxes.SetWorld(glm::mat4(1.0f));
    engine::LightMaterial material;
    material.specularColor = glm::vec3(0.1f);
    const glm::vec4 colors[3] = {glm::vec4(0.45f, 0.5f, 0.45f, 1.0f),
                                 glm::vec4(0.75f, 0.6f, 0.4f, 1.0f),
                                 glm::vec4(0.55f, 0.45f, 0.6f, 1.0f)};
    const auto floorGeometry = engine::MakeGroundPlane(6.0f, 4);
    engine::MeshBuffer floor(floorGeometry.vertices, floorGeometry.indices);
    material.diffuseColor = colors[0];
    boxes.Lighting().SetMaterial(material);
    floor.Bind();
    floor.DrawAll();
    for (int i = 0; i < 2; ++i) {
      const auto geometry = engine::MakeBox(kSteps[i].center, kSteps[i].size);
      engine::MeshBuffer box(geometry.vertices, geometry.indices);
      material.diffuseColor = colors[1 + i];
      boxes.Lighting().SetMaterial(material);
      box.Bind();
      box.DrawAll();
    }
    engine::AnimatedModelEffect effect;
    engine::GpuModel gpuModel(*hero, "hero");
    effect.SetView(camera.View());
    effect.SetProjection(camera.Projection());
    effect.SetWorld(world);
    effect.SetBonePaletteRows(engine::RowsOf(model.AffinePalette().data()), model.BoneCount());
    effect.Apply();
    effect.Lighting().SetLights(lights, camera.position);
    gpuModel.Draw(effect);
    EXPECT_EQ(engine::GlErrorString(), "");
    shot.image = device->ReadPixels();
  }
  return shot;
}

class FootIkScreenshot : public ::testing::TestWithParam<std::tuple<engine::Backend, bool>> {};

TEST_P(FootIkScreenshot, HeroAcrossTwoSteps) {
  if (!Exists(std::string(WALKER_CONTENT_DIR) + "/hero.model")) {
    GTEST_SKIP() << "the default hero was not built in " << WALKER_CONTENT_DIR;
  }
  const auto [backend, footIk] = GetParam();
  const std::string golden = footIk ? "feet_on_steps_ik" : "feet_on_steps_no_ik";
  const Shot shot = RenderHeroOnSteps(backend, footIk);
  engine::SavePng(shot.image, testing_support::TestOutputPath(
                                  golden + "_" + engine::BackendName(backend) + ".png"));
  // Left foot over the higher step, right foot over the lower one.
  EXPECT_NEAR(shot.ground[0], 0.35f, 1e-5f);
  EXPECT_NEAR(shot.ground[1], 0.15f, 1e-5f);
  if (footIk) {
    for (int leg = 0; leg < 2; ++leg) EXPECT_NEAR(shot.soles[leg].y, shot.ground[leg], 0.02f);
  } else {
    EXPECT_LT(shot.soles[0].y, shot.ground[0] - 0.15f);  // sunk into the higher step
  }
  EXPECT_EQ(testing_support::CheckGolden(shot.image, golden), "");
}

INSTANTIATE_TEST_SUITE_P(Headless, FootIkScreenshot,
                         ::testing::Combine(testing_support::HeadlessBackends(), ::testing::Bool()),
                         [](const auto& info) {
                           return std::string(engine::BackendName(std::get<0>(info.param))) +
                                  (std::get<1>(info.param) ? "_ik" : "_no_ik");
                         });

}  // namespace
