// The XNA-style loop: fixed-step accounting, bounded catch-up, component ordering, Enabled/Visible.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/app/game.h"
#include "engine/core/game_services.h"
#include "engine/core/step_timer.h"

namespace {

using engine::GameTime;
using engine::StepTimer;
using engine::StepTimerSettings;

TEST(StepTimer, FixedStepRunsWholeStepsAndCarriesTheRemainder) {
  StepTimer timer;  // 1/60 s
  EXPECT_EQ(timer.Advance(1.0 / 120.0), 0);
  EXPECT_EQ(timer.Advance(1.0 / 120.0), 1);
  EXPECT_EQ(timer.Advance(2.5 / 60.0), 2);
  EXPECT_NEAR(timer.Accumulated(), 0.5 / 60.0, 1e-9);
  EXPECT_DOUBLE_EQ(timer.StepSeconds(), 1.0 / 60.0);
  EXPECT_FALSE(timer.RunningSlowly());
}

TEST(StepTimer, SixtyHertzFramesRunOneStepEach) {
  StepTimer timer;
  int total = 0;
  for (int frame = 0; frame < 600; ++frame) {
    const int steps = timer.Advance(1.0 / 60.0);
    EXPECT_EQ(steps, 1) << "frame " << frame;
    total += steps;
  }
  EXPECT_EQ(total, 600);
}

TEST(StepTimer, CatchUpAfterAStallIsBounded) {
  StepTimerSettings settings;
  settings.maxStepsPerFrame = 5;
  StepTimer timer(settings);
  const int steps = timer.Advance(5.0);  // a five-second stall
  EXPECT_EQ(steps, 5);
  EXPECT_TRUE(timer.RunningSlowly());
  EXPECT_NEAR(timer.Accumulated(), 0.0, 1e-9);  // the rest of the stall is dropped
  EXPECT_EQ(timer.Advance(1.0 / 60.0), 1);      // and the next frame is normal again
  EXPECT_FALSE(timer.RunningSlowly());
}

TEST(StepTimer, VariableStepUsesTheMeasuredTimeClamped) {
  StepTimerSettings settings;
  settings.fixedTimeStep = false;
  StepTimer timer(settings);
  EXPECT_EQ(timer.Advance(0.021), 1);
  EXPECT_DOUBLE_EQ(timer.StepSeconds(), 0.021);
  EXPECT_EQ(timer.Advance(3.0), 1);
  EXPECT_DOUBLE_EQ(timer.StepSeconds(), 5.0 / 60.0);
  EXPECT_TRUE(timer.RunningSlowly());
  EXPECT_EQ(timer.Advance(-1.0), 0);  // a clock that went backwards runs nothing
}

// Records the order in which components are updated and drawn.
class Recorder : public engine::DrawableGameComponent {
 public:
  Recorder(engine::Game* game, std::string name, std::vector<std::string>* log)
      : DrawableGameComponent(game), name_(std::move(name)), log_(log) {}
  void Update(const GameTime&) override { log_->push_back("u:" + name_); }
  void Draw(const GameTime&) override { log_->push_back("d:" + name_); }

 private:
  std::string name_;
  std::vector<std::string>* log_;
};

class Ticker : public engine::GameComponent {
 public:
  explicit Ticker(engine::Game* game) : GameComponent(game) {}
  void Update(const GameTime& time) override { seen = time.total; }
  double seen = 0.0;
};

TEST(Game, ComponentsRunInUpdateOrderAndDrawOrder) {
  engine::Game game{engine::GameSettings{}};
  std::vector<std::string> log;
  auto* a = game.AddComponent<Recorder>("a", &log);
  auto* b = game.AddComponent<Recorder>("b", &log);
  auto* c = game.AddComponent<Recorder>("c", &log);
  a->SetUpdateOrder(2);
  b->SetUpdateOrder(0);
  c->SetUpdateOrder(1);
  a->SetDrawOrder(0);
  b->SetDrawOrder(5);
  c->SetDrawOrder(-1);
  const GameTime time{1.0 / 60.0, 1.0 / 60.0};
  game.Update(time);
  game.Draw(time);
  EXPECT_EQ(log, (std::vector<std::string>{"u:b", "u:c", "u:a", "d:c", "d:a", "d:b"}));
}

TEST(Game, EqualOrdersKeepInsertionOrder) {
  engine::Game game{engine::GameSettings{}};
  std::vector<std::string> log;
  for (const char* name : {"x", "y", "z"}) game.AddComponent<Recorder>(name, &log);
  game.Update(GameTime{});
  EXPECT_EQ(log, (std::vector<std::string>{"u:x", "u:y", "u:z"}));
}

TEST(Game, DisabledComponentsAreNotUpdatedAndInvisibleOnesNotDrawn) {
  engine::Game game{engine::GameSettings{}};
  std::vector<std::string> log;
  auto* a = game.AddComponent<Recorder>("a", &log);
  auto* b = game.AddComponent<Recorder>("b", &log);
  a->SetEnabled(false);
  b->SetVisible(false);
  game.Update(GameTime{});
  game.Draw(GameTime{});
  EXPECT_EQ(log, (std::vector<std::string>{"u:b", "d:a"}));
  a->SetEnabled(true);
  log.clear();
  game.Update(GameTime{});
  EXPECT_EQ(log, (std::vector<std::string>{"u:a", "u:b"}));
}

TEST(Game, ComponentsSeeTheLoopTime) {
  engine::Game game{engine::GameSettings{}};
  auto* ticker = game.AddComponent<Ticker>();
  game.Update(GameTime{0.5, 2.5});
  EXPECT_DOUBLE_EQ(ticker->seen, 2.5);
}

TEST(GameServices, RegistersAndFindsByType) {
  engine::GameServices services;
  int number = 7;
  std::string text = "hello";
  services.Add(&number);
  services.Add(&text);
  EXPECT_EQ(services.Find<int>(), &number);
  EXPECT_EQ(&services.Get<std::string>(), &text);
  EXPECT_EQ(services.Find<double>(), nullptr);
  EXPECT_THROW(services.Get<double>(), std::logic_error);
  services.Remove<int>();
  EXPECT_EQ(services.Find<int>(), nullptr);
}

}  // namespace
