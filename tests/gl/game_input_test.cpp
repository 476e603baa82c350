// The game's input path: key names, the --input script format, and InputState's queued presses.
// These need no GL context; they live with the game's tests.

#include <gtest/gtest.h>

#include <stdexcept>

#include "engine/input/input_script.h"
#include "engine/input/input_state.h"
#include "engine/input/keys.h"

namespace {

using engine::InputScript;
using engine::InputState;
using engine::Key;

TEST(GameInputKeys, NamesAreCaseInsensitiveAndRoundTrip) {
  Key key;
  ASSERT_TRUE(engine::KeyFromName("shift", &key));
  EXPECT_EQ(key, Key::kShift);
  ASSERT_TRUE(engine::KeyFromName("ESC", &key));
  EXPECT_EQ(key, Key::kEscape);
  ASSERT_TRUE(engine::KeyFromName("f12", &key));
  EXPECT_EQ(key, Key::kF12);
  EXPECT_FALSE(engine::KeyFromName("Ctrl", &key));
  EXPECT_FALSE(engine::KeyFromName("", &key));
  EXPECT_FALSE(engine::KeyFromName("Shif", &key));
  for (int i = 0; i < engine::kKeyCount; ++i) {
    const Key original = static_cast<Key>(i);
    ASSERT_TRUE(engine::KeyFromName(engine::KeyName(original), &key)) << i;
    EXPECT_EQ(key, original);
  }
}

TEST(GameInputScript, ParsesTheContractExample) {
  const InputScript script = InputScript::Parse("W:0-2.0,Shift:1.0-2.0");
  ASSERT_EQ(script.Ranges().size(), 2u);
  EXPECT_EQ(script.Ranges()[0].key, Key::kW);
  EXPECT_DOUBLE_EQ(script.Ranges()[0].start, 0.0);
  EXPECT_DOUBLE_EQ(script.Ranges()[0].end, 2.0);
  EXPECT_EQ(script.Ranges()[1].key, Key::kShift);
  EXPECT_DOUBLE_EQ(script.Ranges()[1].start, 1.0);
  EXPECT_DOUBLE_EQ(script.EndTime(), 2.0);
}

TEST(GameInputScript, HoldsKeysOverHalfOpenRanges) {
  const InputScript script = InputScript::Parse("W:0-2,Shift:1-2,W:3-3.5");
  InputState input;  // each Apply() is a step of its own, closed by EndStep() as the game does
  script.Apply(0.0, input);
  EXPECT_TRUE(input.Down(Key::kW));
  EXPECT_FALSE(input.Down(Key::kShift));
  input.EndStep();
  script.Apply(1.5, input);
  EXPECT_TRUE(input.Down(Key::kW));
  EXPECT_TRUE(input.Down(Key::kShift));
  input.EndStep();
  script.Apply(2.0, input);  // END is exclusive
  EXPECT_FALSE(input.Down(Key::kW));
  EXPECT_FALSE(input.Down(Key::kShift));
  input.EndStep();
  script.Apply(3.2, input);  // a key may be held in several ranges
  EXPECT_TRUE(input.Down(Key::kW));
}

TEST(GameInputScript, LeavesUnscriptedKeysToTheKeyboard) {
  const InputScript script = InputScript::Parse("W:0-1");
  InputState input;
  input.SetKey(Key::kD, true);
  script.Apply(5.0, input);
  EXPECT_TRUE(input.Down(Key::kD));
  EXPECT_FALSE(input.Down(Key::kW));
}

TEST(GameInputScript, RejectsBadEntriesWithAMessageNamingThem) {
  const char* bad[] = {"",       "W",       "W:1",   "W:a-2", "W:2-1", "Ctrl:0-1", "W:0-1,,S:0-1",
                       "W:-1-2", "W:0-inf", "W:0-1x"};
  for (const char* text : bad) {
    try {
      InputScript::Parse(text);
      ADD_FAILURE() << "accepted '" << text << "'";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find("--input"), std::string::npos) << error.what();
    }
  }
}

TEST(GameInputState, PressedIsTrueOnlyOnTheStepAKeyGoesDown) {
  InputState input;
  input.SetKey(Key::kSpace, true);
  EXPECT_TRUE(input.Pressed(Key::kSpace));
  input.EndStep();
  EXPECT_TRUE(input.Down(Key::kSpace));
  EXPECT_FALSE(input.Pressed(Key::kSpace));
  input.SetKey(Key::kSpace, false);
  input.EndStep();
  input.SetKey(Key::kSpace, true);
  EXPECT_TRUE(input.Pressed(Key::kSpace));
}

TEST(GameInputState, ATapBetweenTwoStepsIsSeenByExactlyOneStep) {
  InputState input;
  input.SetKey(Key::kEscape, true);  // down and up again between two polls of a slow frame
  input.SetKey(Key::kEscape, false);
  EXPECT_TRUE(input.Pressed(Key::kEscape));
  EXPECT_TRUE(input.Down(Key::kEscape));  // the tap acts for the one step that sees it
  input.EndStep();
  EXPECT_FALSE(input.Pressed(Key::kEscape));
  EXPECT_FALSE(input.Down(Key::kEscape));
  // Two taps before a step are two presses, one per step.
  for (int tap = 0; tap < 2; ++tap) {
    input.SetKey(Key::kSpace, true);
    input.SetKey(Key::kSpace, false);
  }
  int presses = 0;
  for (int step = 0; step < 4; ++step, input.EndStep()) presses += input.Pressed(Key::kSpace);
  EXPECT_EQ(presses, 2);
  // Mouse buttons queue their presses the same way.
  input.SetMouseButton(0, true);
  input.SetMouseButton(0, false);
  EXPECT_TRUE(input.MousePressed(0));
  EXPECT_TRUE(input.MouseDown(0));
  input.EndStep();
  EXPECT_FALSE(input.MousePressed(0));
  EXPECT_FALSE(input.MouseDown(0));
  EXPECT_FALSE(input.MousePressed(5));
}

TEST(GameInputState, AKeyHeldOverManyStepsIsPressedOnce) {
  InputState input;
  input.SetKey(Key::kP, true);
  int presses = 0;
  for (int step = 0; step < 10; ++step, input.EndStep()) {
    input.SetKey(Key::kP, true);  // sources repeat the held state every poll
    presses += input.Pressed(Key::kP);
    EXPECT_TRUE(input.Down(Key::kP));
  }
  EXPECT_EQ(presses, 1);
  input.SetKey(Key::kP, true);
  input.Clear();  // focus loss drops queued presses with the held keys
  EXPECT_FALSE(input.Pressed(Key::kP));
}

TEST(GameInputScript, ARangeShorterThanAStepIsOneTap) {
  const double step = 1.0 / 60.0;
  const InputScript script = InputScript::Parse("Space:1.001-1.01,P:1.001-1.5,F1:1-1");
  InputState input;
  int spacePresses = 0, spaceDownSteps = 0, pPresses = 0, pDownSteps = 0, f1Presses = 0;
  for (int i = 0; i < 120; ++i, input.EndStep()) {
    script.Apply(i * step, (i + 1) * step, input);
    spacePresses += input.Pressed(Key::kSpace);
    spaceDownSteps += input.Down(Key::kSpace);
    pPresses += input.Pressed(Key::kP);
    pDownSteps += input.Down(Key::kP);
    f1Presses += input.Pressed(Key::kF1);
  }
  EXPECT_EQ(spacePresses, 1);  // the tap holds no step start, yet one step sees it
  EXPECT_EQ(spaceDownSteps, 1);
  EXPECT_EQ(pPresses, 1);     // a range that reaches the next step start is an ordinary hold
  EXPECT_EQ(pDownSteps, 29);  // steps starting at 61/60 ... 89/60
  EXPECT_EQ(f1Presses, 0);    // an empty range holds nothing
}

TEST(GameInputState, MouseDeltaAccumulatesPerStepAndIgnoresTheFirstReport) {
  InputState input;
  input.SetMousePosition({100.0f, 50.0f});
  EXPECT_EQ(input.MouseDelta(), glm::vec2(0.0f));
  input.SetMousePosition({110.0f, 45.0f});
  input.SetMousePosition({115.0f, 45.0f});
  EXPECT_EQ(input.MouseDelta(), glm::vec2(15.0f, -5.0f));
  input.AddWheel(1.0f);
  input.AddWheel(2.0f);
  EXPECT_FLOAT_EQ(input.Wheel(), 3.0f);
  input.EndStep();
  EXPECT_EQ(input.MouseDelta(), glm::vec2(0.0f));
  EXPECT_FLOAT_EQ(input.Wheel(), 0.0f);
  input.SetMouseButton(1, true);
  EXPECT_TRUE(input.MouseDown(1));
  input.SetMouseButton(7, true);  // out of range: ignored, not a crash
  EXPECT_FALSE(input.MouseDown(7));
  input.Clear();
  EXPECT_FALSE(input.MouseDown(1));
}

}  // namespace
