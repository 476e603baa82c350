// The real WalkerGame survives what players' machines do to it: a surface minimised to 0x0, a storm
// of resizes, a multi-second stall, after which catch-up is bounded instead of running hundreds of
// updates or jumping the animation, and frames so slow that a tapped key goes down and up between
// two polls.

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "engine/graphics/gl.h"
#include "game/options.h"
#include "game/walker_game.h"

namespace {

walker::Options HeadlessOptions(long long updates, const char* input) {
  const char* argv[] = {"walker", "--backend", "egl", "--size", "320x180", "--input", input};
  std::string error;
  auto options = walker::ParseOptions(7, const_cast<char**>(argv), &error);
  EXPECT_TRUE(options) << error;
  options->game.maxUpdates = updates;
  return *options;
}

// Resizes the surface from inside the game every update: minimised (0x0) for a while, then a
// storm of sizes, then the original size again.
class ResizingGame : public walker::WalkerGame {
 public:
  using WalkerGame::WalkerGame;
  void Update(const engine::GameTime& time) override {
    WalkerGame::Update(time);
    ++updates;
    if (updates >= 30 && updates < 60) {
      Device().ResizeOffscreen(0, 0);
    } else if (updates >= 60 && updates < 180) {
      seed = seed * 1664525u + 1013904223u;  // deterministic sizes, 1 to 640 pixels a side
      Device().ResizeOffscreen(1 + (seed >> 8) % 640, 1 + (seed >> 20) % 640);
    } else {
      Device().ResizeOffscreen(320, 180);
    }
  }
  void Draw(const engine::GameTime& time) override {
    WalkerGame::Draw(time);
    glErrors += engine::GlErrorString().empty() ? 0 : 1;
  }
  int updates = 0;
  int glErrors = 0;
  uint32_t seed = 12345u;
};

TEST(GameReliability, SurvivesMinimisingAndResizeStorms) {
  ResizingGame game(HeadlessOptions(240, "W:0-4"));
  ASSERT_EQ(game.Run(), 0);
  EXPECT_EQ(game.UpdateCount(), 240);
  EXPECT_EQ(game.glErrors, 0);
  // The character kept walking through all of it: 4 s at about 1.4 m/s.
  EXPECT_GT(glm::length(game.Character().Position()), 3.0f);
}

// Stalls the whole process for two seconds in one update, as a debugger or a swapped-out machine
// would, with the loop on the wall clock (not lockstep).
class StallingGame : public walker::WalkerGame {
 public:
  using WalkerGame::WalkerGame;
  void Update(const engine::GameTime& time) override {
    WalkerGame::Update(time);
    ++updatesSinceDraw;
    sawRunningSlowly |= time.runningSlowly;
    if (UpdateCount() == 10) std::this_thread::sleep_for(std::chrono::seconds(2));
  }
  void Draw(const engine::GameTime& time) override {
    WalkerGame::Draw(time);
    if (UpdateCount() > 11) maxUpdatesPerFrame = std::max(maxUpdatesPerFrame, updatesSinceDraw);
    updatesSinceDraw = 0;
  }
  int updatesSinceDraw = 0;
  int maxUpdatesPerFrame = 0;
  bool sawRunningSlowly = false;
};

TEST(GameReliability, StallCatchUpIsBounded) {
  walker::Options options = HeadlessOptions(40, "W:0-10");
  options.game.lockstep = false;  // real time, as in a window
  StallingGame game(options);
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(game.Run(), 0);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(game.UpdateCount(), 40);
  EXPECT_TRUE(game.sawRunningSlowly);
  // At most maxStepsPerFrame updates run in the frame after the stall, not the ~120 it covered.
  EXPECT_LE(game.maxUpdatesPerFrame, options.game.timing.maxStepsPerFrame);
  // Game time is whole steps: the stall did not jump the simulation or the animation ahead.
  EXPECT_NEAR(game.Time().total, 40.0 / 60.0, 1e-9);
  EXPECT_GT(seconds, 2.0);
}

// Frames of 200 ms, as a software renderer in a window gives, with the loop on the wall clock: each
// frame runs the bounded catch-up, several updates. A key event is injected after one frame's Draw,
// where GLFW's callbacks would deliver it during the next poll.
class SlowFrameGame : public walker::WalkerGame {
 public:
  SlowFrameGame(const walker::Options& options, bool release)
      : WalkerGame(options), release_(release) {}
  void Update(const engine::GameTime& time) override {
    pressedSteps += Input().Pressed(engine::Key::kP);
    ++updatesSinceDraw;
    WalkerGame::Update(time);
  }
  void Draw(const engine::GameTime& time) override {
    WalkerGame::Draw(time);
    maxUpdatesPerFrame = std::max(maxUpdatesPerFrame, updatesSinceDraw);
    updatesSinceDraw = 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    if (++frames == 3) {
      Input().SetKey(engine::Key::kP, true);
      if (release_) Input().SetKey(engine::Key::kP, false);
    }
  }
  int pressedSteps = 0;
  int frames = 0;
  int updatesSinceDraw = 0;
  int maxUpdatesPerFrame = 0;

 private:
  bool release_;
};

TEST(GameReliability, ATapInsideOneSlowFrameIsSeenOnce) {
  walker::Options options = HeadlessOptions(30, "W:0-10");
  options.game.lockstep = false;
  SlowFrameGame game(options, /*release=*/true);
  ASSERT_EQ(game.Run(), 0);
  EXPECT_GT(game.maxUpdatesPerFrame, 1);  // the frames really ran catch-up
  EXPECT_EQ(game.pressedSteps, 1);
}

TEST(GameReliability, AKeyHeldAcrossCatchUpUpdatesIsPressedOnce) {
  walker::Options options = HeadlessOptions(30, "W:0-10");
  options.game.lockstep = false;
  SlowFrameGame game(options, /*release=*/false);
  ASSERT_EQ(game.Run(), 0);
  EXPECT_GT(game.maxUpdatesPerFrame, 1);
  EXPECT_EQ(game.pressedSteps, 1);
}

}  // namespace
