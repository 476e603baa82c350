// Screenshot tests on models from real exporters (../shared/assets): each is compiled through the
// content pipeline, posed at a fixed clip time, skinned by the GPU effect, and compared with a
// committed golden on both headless backends.

#include <gtest/gtest.h>

#include <filesystem>

#include "engine/content/content_manager.h"
#include "support/headless_device.h"
#include "support/image_compare.h"
#include "support/posed_model_renderer.h"
#include "tools/pipeline/pipeline.h"

namespace {

struct Case {
  const char* name;
  const char* file;
  const char* clip;
  float time;
  const char* propFile;  // attached to propBone, or null
  const char* propBone;
};

const Case kCases[] = {
    {"robot_walk", "robot.glb", "Robot_Walking", 0.5f, nullptr, nullptr},
    {"girl_run", "girl.glb", "RunTrack", 0.3f, nullptr, nullptr},
    {"greenman_hat", "greenman.glb", "2_move", 0.4f, "greenman_hat.glb", "socket_hat"},
    {"rigged_figure", "rigged_figure.glb", "clip0", 0.6f, nullptr, nullptr},
};

std::shared_ptr<const engine::ModelData> Compile(const std::string& file) {
  return std::make_shared<const engine::ModelData>(
      pipeline::CompileModel(std::string(WALKER_SHARED_ASSETS) + "/" + file));
}

// The project's own hero, generated and compiled at build time, read back through the content
// manager like the game does: walking, and waving.
class HeroScreenshot : public ::testing::TestWithParam<std::tuple<const char*, engine::Backend>> {};

TEST_P(HeroScreenshot, MatchesGolden) {
  engine::ContentManager content(WALKER_CONTENT_DIR);
  testing_support::PoseRequest request;
  request.model = content.Load<engine::ModelData>("hero");
  request.clip = std::get<0>(GetParam());
  request.time = 0.3f;
  EXPECT_EQ(testing_support::RenderPosedAndCheckGolden(request, std::get<1>(GetParam()),
                                                       std::string("hero_") + request.clip),
            "");
}

INSTANTIATE_TEST_SUITE_P(Content, HeroScreenshot,
                         ::testing::Combine(::testing::Values("walk", "wave"),
                                            testing_support::HeadlessBackends()),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param)) + "_" +
                                  engine::BackendName(std::get<1>(info.param));
                         });

class RealModelScreenshot : public ::testing::TestWithParam<std::tuple<Case, engine::Backend>> {};

TEST_P(RealModelScreenshot, MatchesGolden) {
  const Case& c = std::get<0>(GetParam());
  if (!std::filesystem::exists(std::string(WALKER_SHARED_ASSETS) + "/" + c.file)) {
    GTEST_SKIP() << "test model " << c.file << " not found in " << WALKER_SHARED_ASSETS
                 << " (the shared assets folder is absent)";
  }
  testing_support::PoseRequest request;
  request.model = Compile(c.file);
  request.clip = c.clip;
  request.time = c.time;
  if (c.propFile) request.props.push_back({Compile(c.propFile), c.propBone});
  EXPECT_EQ(testing_support::RenderPosedAndCheckGolden(request, std::get<1>(GetParam()), c.name),
            "");
}

INSTANTIATE_TEST_SUITE_P(Assets, RealModelScreenshot,
                         ::testing::Combine(::testing::ValuesIn(kCases),
                                            testing_support::HeadlessBackends()),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param).name) + "_" +
                                  engine::BackendName(std::get<1>(info.param));
                         });

}  // namespace
