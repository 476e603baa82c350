// The input record: what a player does between polls, recorded per step and replayed through
// InputScript, gives every step the same keys, presses, buttons, mouse motion, wheel and gamepad.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "engine/input/input_recorder.h"
#include "engine/input/input_script.h"

namespace {

using engine::InputRecorder;
using engine::InputScript;
using engine::InputState;
using engine::Key;

constexpr double kStep = 1.0 / 60.0;

// What one step sees of the input.
struct StepView {
  std::vector<bool> down, pressed;
  glm::vec2 delta{0.0f};
  float wheel = 0.0f;
  engine::GamepadState pad;
};

StepView View(const InputState& input) {
  StepView view;
  for (int k = 0; k < engine::kKeyCount; ++k) {
    view.down.push_back(input.Down(static_cast<Key>(k)));
    view.pressed.push_back(input.Pressed(static_cast<Key>(k)));
  }
  for (int b = 0; b < 3; ++b) {
    view.down.push_back(input.MouseDown(b));
    view.pressed.push_back(input.MousePressed(b));
  }
  view.delta = input.MouseDelta();
  view.wheel = input.Wheel();
  view.pad = input.Gamepad();
  return view;
}

std::string TempPath(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string("walker_") + name)).string();
}

TEST(InputRecord, ReplayGivesEveryStepWhatThePlayedStepSaw) {
  std::mt19937 random(17);
  const std::string path = TempPath("record_roundtrip.txt");
  InputRecorder recorder;
  recorder.Open(path);
  InputState played;
  std::vector<StepView> seen;
  glm::vec2 cursor(300.0f, 200.0f);
  played.SetMousePosition(cursor);
  const int steps = 900;
  for (int step = 0; step < steps; ++step) {
    // Between two polls: a few key and button changes, some of them a full tap or a release and
    // press of a held key, cursor motion, the wheel and now and then the gamepad.
    const int changes = std::uniform_int_distribution<int>(0, 3)(random);
    for (int c = 0; c < changes; ++c) {
      const int control = std::uniform_int_distribution<int>(0, engine::kKeyCount + 2)(random);
      const int kind = std::uniform_int_distribution<int>(0, 3)(random);  // down, up, tap, re-press
      const auto set = [&](bool down) {
        if (control < engine::kKeyCount) {
          played.SetKey(static_cast<Key>(control), down);
        } else {
          played.SetMouseButton(control - engine::kKeyCount, down);
        }
      };
      if (kind == 0) set(true);
      if (kind == 1) set(false);
      if (kind == 2) set(true), set(false);
      if (kind == 3) set(false), set(true);
    }
    if (random() % 3 == 0) {
      cursor += glm::vec2(float(int(random() % 41) - 20), float(int(random() % 21) - 10));
      played.SetMousePosition(cursor);
    }
    if (random() % 17 == 0) played.AddWheel(random() % 2 ? 1.0f : -1.0f);
    if (random() % 40 == 0) {
      engine::GamepadState& pad = played.Gamepad();
      pad.connected = true;
      pad.leftStick = glm::vec2(float(random() % 201) / 100.0f - 1.0f, 0.25f);
      pad.rightStick = glm::vec2(0.0f, float(random() % 201) / 100.0f - 1.0f);
      pad.run = random() % 2;
      pad.action = random() % 2;
    }
    recorder.Record(step * kStep, (step + 1) * kStep, played, true);
    seen.push_back(View(played));
    played.EndStep();
  }
  EXPECT_FALSE(std::filesystem::exists(path)) << "the record appeared before Close()";
  recorder.Close(steps * kStep);

  const InputScript script = InputScript::FromArgument(path);
  std::remove(path.c_str());
  // The last entry lies in the last step, so a replay runs exactly as many steps.
  EXPECT_GE(script.EndTime(), (steps - 1) * kStep);
  EXPECT_LT(script.EndTime(), steps * kStep);
  InputState replayed;
  int mismatches = 0;
  for (int step = 0; step < steps && mismatches < 5; ++step) {
    script.Apply(step * kStep, (step + 1) * kStep, replayed);
    const StepView view = View(replayed);
    const StepView& want = seen[step];
    for (size_t c = 0; c < want.down.size(); ++c) {
      if (view.down[c] != want.down[c] || view.pressed[c] != want.pressed[c]) {
        ADD_FAILURE() << "step " << step << " control " << c << ": down/pressed " << view.down[c]
                      << view.pressed[c] << ", played " << want.down[c] << want.pressed[c];
        ++mismatches;
      }
    }
    EXPECT_EQ(view.delta, want.delta) << "step " << step;
    EXPECT_EQ(view.wheel, want.wheel) << "step " << step;
    EXPECT_EQ(view.pad.leftStick, want.pad.leftStick) << "step " << step;
    EXPECT_EQ(view.pad.rightStick, want.pad.rightStick) << "step " << step;
    EXPECT_EQ(view.pad.run, want.pad.run) << "step " << step;
    EXPECT_EQ(view.pad.action, want.pad.action) << "step " << step;
    replayed.EndStep();
  }
}

TEST(InputRecord, ATapOfAHeldKeyIsReplayedAsAPress) {
  const std::string path = TempPath("record_repress.txt");
  InputRecorder recorder;
  recorder.Open(path);
  InputState played;
  played.SetKey(Key::kSpace, true);
  for (int step = 0; step < 6; ++step) {
    if (step == 3) played.SetKey(Key::kSpace, false), played.SetKey(Key::kSpace, true);
    recorder.Record(step * kStep, (step + 1) * kStep, played, true);
    played.EndStep();
  }
  recorder.Close(6 * kStep);
  const InputScript script = InputScript::FromArgument(path);
  std::remove(path.c_str());
  InputState replayed;
  std::string presses;
  for (int step = 0; step < 6; ++step) {
    script.Apply(step * kStep, (step + 1) * kStep, replayed);
    presses += replayed.Pressed(Key::kSpace) ? 'P' : (replayed.Down(Key::kSpace) ? 'd' : '.');
    replayed.EndStep();
  }
  EXPECT_EQ(presses, "PddPdd");
}

TEST(InputRecord, MouseTakenByAPanelIsLeftOut) {
  const std::string path = TempPath("record_panel.txt");
  InputRecorder recorder;
  recorder.Open(path);
  InputState played;
  played.SetMousePosition(glm::vec2(10.0f));
  played.SetMousePosition(glm::vec2(30.0f, 10.0f));
  played.AddWheel(1.0f);
  recorder.Record(0.0, kStep, played, false);
  recorder.Close(kStep);
  const InputScript script = InputScript::FromArgument(path);
  std::remove(path.c_str());
  EXPECT_TRUE(script.MouseMotions().empty());
  EXPECT_TRUE(script.WheelTurns().empty());
}

TEST(InputRecord, AnUnwritablePathIsNamed) {
  InputRecorder recorder;
  try {
    recorder.Open("/nonexistent-folder/record.txt");
    FAIL() << "opened";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent-folder/record.txt"), std::string::npos)
        << error.what();
  }
}

TEST(InputScriptFile, BadLinesAreNamedWithTheFileAndLine) {
  const std::string path = TempPath("bad_script.txt");
  for (const char* bad : {"W:0-1\nMouse:1:x:2\n", "# comment\nPad:1:0:0:0:0:2:0\n",
                          "W:0-1\nWheel:-1:1\n", "W:0-1\n\nEnd:soon\n", "Ctrl:0-1\n"}) {
    {
      std::FILE* file = std::fopen(path.c_str(), "w");
      ASSERT_NE(file, nullptr);
      std::fputs(bad, file);
      std::fclose(file);
    }
    try {
      InputScript::FromArgument(path);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const std::invalid_argument& error) {
      const std::string message = error.what();
      EXPECT_EQ(message.rfind(path + ": line ", 0), 0u) << message;
    }
  }
  std::remove(path.c_str());
  try {
    InputScript::FromArgument("no-such-record.txt");
    ADD_FAILURE() << "accepted a missing file";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("no-such-record.txt"), std::string::npos);
  }
}

}  // namespace
