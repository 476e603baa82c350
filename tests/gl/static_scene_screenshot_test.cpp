// Screenshot tests of the headless backends: a lit, textured box on a ground plane, rendered
// through the static-model effect on EGL and on OSMesa, compared with a committed golden and with
// each other.

#include <gtest/gtest.h>

#include <memory>

#include "engine/graphics/camera.h"
#include "engine/graphics/gl.h"
#include "engine/graphics/graphics_device.h"
#include "engine/graphics/mesh_buffer.h"
#include "engine/graphics/primitives.h"
#include "engine/graphics/static_model_effect.h"
#include "engine/graphics/texture2d.h"
#include "support/headless_device.h"
#include "support/image_compare.h"

namespace {

engine::Image RenderStaticScene(engine::Backend backend) {
  auto device = testing_support::MakeHeadlessDevice(backend, 320, 240);
  engine::Image image;
  {
    engine::StaticModelEffect effect;
    const uint8_t light[3] = {225, 220, 200}, dark[3] = {70, 90, 120};
    auto checker = engine::Texture2D::Checker(128, 8, light, dark);
    const auto groundGeometry = engine::MakeGroundPlane(8.0f, 8);
    const auto boxGeometry = engine::MakeBox(glm::vec3(0.0f, 0.5f, 0.0f), glm::vec3(1.0f));
    engine::MeshBuffer ground(groundGeometry.vertices, groundGeometry.indices);
    engine::MeshBuffer box(boxGeometry.vertices, boxGeometry.indices);

    engine::Camera camera;
    camera.position = glm::vec3(2.5f, 2.2f, 3.5f);
    camera.target = glm::vec3(0.0f, 0.4f, 0.0f);
    camera.aspect = 320.0f / 240.0f;
    engine::SceneLights lights;
    lights.ambient = glm::vec3(0.15f);
    lights.lights[0] = {glm::vec3(3.0f, 4.0f, 2.0f), glm::vec3(0.9f, 0.8f, 0.65f)};
    lights.lights[1] = {glm::vec3(-3.0f, 2.0f, -1.0f), glm::vec3(0.3f, 0.4f, 0.7f)};

    device->BeginFrame();
    glClearColor(0.1f, 0.12f, 0.16f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    effect.Begin(camera, lights);
    engine::LightMaterial material;
    material.specularColor = glm::vec3(0.4f);
    effect.Lighting().SetMaterial(material);
    effect.Lighting().SetTexture(checker.get(), glm::vec2(0.5f));
    effect.SetWorld(glm::mat4(1.0f));
    ground.Bind();
    ground.DrawAll();
    material.diffuseColor = glm::vec4(0.9f, 0.55f, 0.3f, 1.0f);
    effect.Lighting().SetMaterial(material);
    effect.Lighting().SetTexture(checker.get(), glm::vec2(2.0f));
    box.Bind();
    box.DrawAll();
    EXPECT_EQ(engine::GlErrorString(), "");
    image = device->ReadPixels();
  }
  return image;
}

class StaticSceneScreenshot : public ::testing::TestWithParam<engine::Backend> {};

TEST_P(StaticSceneScreenshot, MatchesGolden) {
  const engine::Image image = RenderStaticScene(GetParam());
  engine::SavePng(image, testing_support::TestOutputPath(std::string("static_scene_") +
                                                         engine::BackendName(GetParam()) + ".png"));
  const std::string failure = testing_support::CheckGolden(image, "static_scene");
  EXPECT_EQ(failure, "");
}

INSTANTIATE_TEST_SUITE_P(Headless, StaticSceneScreenshot, testing_support::HeadlessBackends(),
                         testing_support::BackendParamName);

TEST(StaticSceneScreenshot, EglAndOsmesaAgree) {
  const engine::Image egl = RenderStaticScene(engine::Backend::kEgl);
  const engine::Image osmesa = RenderStaticScene(engine::Backend::kOsmesa);
  const testing_support::Tolerance tolerance;
  const auto result = testing_support::CompareImages(egl, osmesa, tolerance);
  EXPECT_TRUE(result.Passed(tolerance)) << result.differentFraction * 100.0 << "% of pixels differ";
}

TEST(GraphicsDevice, ReadPixelsIsTopRowFirst) {
  auto device = testing_support::MakeHeadlessDevice(engine::Backend::kAuto, 16, 8);
  device->BeginFrame();
  glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 4, 16, 4);  // GL's upper half: rows 4..7 counted from the bottom
  glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  const engine::Image image = device->ReadPixels();
  ASSERT_EQ(image.width, 16);
  ASSERT_EQ(image.height, 8);
  EXPECT_EQ(image.Pixel(0, 0)[0], 255);  // top row red
  EXPECT_EQ(image.Pixel(0, 0)[2], 0);
  EXPECT_EQ(image.Pixel(0, 7)[0], 0);  // bottom row blue
  EXPECT_EQ(image.Pixel(0, 7)[2], 255);
}

}  // namespace
