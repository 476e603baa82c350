// Screenshot goldens of the game scene: walker itself runs headless on EGL and on OSMesa with a
// scripted walk and writes its last frame, which must match the committed golden on both.

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "engine/content/image.h"
#include "engine/graphics/graphics_device.h"
#include "support/headless_device.h"
#include "support/image_compare.h"

namespace {

struct GameShot {
  const char* golden;
  const char* arguments;
};

// Fixed game times: 1.5 s walking with a turn, 2.5 s running across the avenue, and standing on
// the stairs with and without foot IK.
const GameShot kShots[] = {
    {"game_walk", "--frames 90 --input W:0-1.5,A:0.6-1.5"},
    {"game_run", "--frames 150 --input W:0-2.5,D:0.5-2.5,Shift:0.8-2.5"},
    // Standing across the first two steps of the stairs, facing +X, the camera orbited to see
    // them: with foot IK the left foot stands on the lower step, without it it hangs in the air.
    {"game_stairs_ik", "--frames 40 --spawn -9,-1.6,90 --input Q:0-0.8"},
    {"game_stairs_no_ik", "--frames 40 --spawn -9,-1.6,90 --input Q:0-0.8 --no-ik"},
};

bool Exists(const std::string& path) {
  return std::ifstream(path).good();
}

class GameScreenshot : public ::testing::TestWithParam<std::tuple<engine::Backend, GameShot>> {};

TEST_P(GameScreenshot, MatchesGolden) {
  const std::string hero = std::string(WALKER_CONTENT_DIR) + "/hero.model";
  if (!Exists(hero)) GTEST_SKIP() << "the default hero was not built (" << hero << ")";
  const auto [backend, shot] = GetParam();
  const std::string name = std::string(shot.golden) + "_" + engine::BackendName(backend);
  const std::string output = testing_support::TestOutputPath(name + ".png");
  const std::string command = std::string(WALKER_BIN_DIR) + "/walker --backend " +
                              engine::BackendName(backend) + " --size 320x180 " + shot.arguments +
                              " --screenshot " + output + " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const engine::Image image = engine::LoadPng(output);
  EXPECT_EQ(testing_support::CheckGolden(image, shot.golden), "") << name;
}

INSTANTIATE_TEST_SUITE_P(Headless, GameScreenshot,
                         ::testing::Combine(testing_support::HeadlessBackends(),
                                            ::testing::ValuesIn(kShots)),
                         [](const auto& info) {
                           return std::string(engine::BackendName(std::get<0>(info.param))) + "_" +
                                  std::get<1>(info.param).golden;
                         });

}  // namespace
