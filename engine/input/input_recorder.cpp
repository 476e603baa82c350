#include "engine/input/input_recorder.h"

#include <algorithm>

namespace engine {
namespace {

const char* ControlName(int control) {
  static const char* const kButtons[] = {"MouseLeft", "MouseRight", "MouseMiddle"};
  return control < kKeyCount ? KeyName(static_cast<Key>(control)) : kButtons[control - kKeyCount];
}

bool SamePad(const GamepadState& a, const GamepadState& b) {
  return a.connected == b.connected && a.leftStick == b.leftStick && a.rightStick == b.rightStick &&
         a.run == b.run && a.action == b.action;
}

}  // namespace

void InputRecorder::Open(const std::string& path, const std::string& note) {
  file_.Open(path, "input record");
  heldSince_.fill(-1.0);
  pad_ = GamepadState{};
  std::fputs("# walker input record: replay with walker --input FILE (see docs/demo.md)\n",
             file_.Stream());
  if (!note.empty()) std::fprintf(file_.Stream(), "# %s\n", note.c_str());
}

void InputRecorder::WriteRange(int control, double start, double end) {
  std::fprintf(file_.Stream(), "%s:%.6f-%.6f\n", ControlName(control), start, end);
}

void InputRecorder::Record(double stepStart, double stepEnd, const InputState& input,
                           bool mouseToGame) {
  if (!file_.IsOpen()) return;
  step_ = stepEnd > stepStart ? stepEnd - stepStart : step_;
  const double quarter = step_ * 0.25;
  const double inside = stepStart + quarter;  // a time that only this step holds
  for (int control = 0; control < kControls; ++control) {
    const bool isKey = control < kKeyCount;
    const Key key = static_cast<Key>(isKey ? control : 0);
    const int button = control - kKeyCount;
    const bool held = isKey ? input.Held(key) : input.MouseHeld(button);
    const bool pressed = isKey ? input.Pressed(key) : input.MousePressed(button);
    double& since = heldSince_[control];
    const bool wasHeld = since >= 0.0;
    // A range opened by this step's press explains the press; any other press is a tap.
    if (wasHeld && !held) {
      WriteRange(control, since, stepStart - quarter);
      since = -1.0;
    }
    if (!wasHeld && held) since = std::max(0.0, stepStart - quarter);
    if (pressed && !(held && !wasHeld)) WriteRange(control, inside, inside + quarter);
  }
  if (mouseToGame) {
    const glm::vec2 delta = input.MouseDelta();
    if (delta != glm::vec2(0.0f)) {
      std::fprintf(file_.Stream(), "Mouse:%.6f:%.9g:%.9g\n", inside, delta.x, delta.y);
    }
    if (input.Wheel() != 0.0f) {
      std::fprintf(file_.Stream(), "Wheel:%.6f:%.9g\n", inside, input.Wheel());
    }
  }
  const GamepadState& pad = input.Gamepad();
  if (!SamePad(pad, pad_)) {
    std::fprintf(file_.Stream(), "Pad:%.6f:%.9g:%.9g:%.9g:%.9g:%d:%d\n", inside, pad.leftStick.x,
                 pad.leftStick.y, pad.rightStick.x, pad.rightStick.y, pad.run ? 1 : 0,
                 pad.action ? 1 : 0);
    pad_ = pad;
  }
}

void InputRecorder::Close(double endTime) {
  if (!file_.IsOpen()) return;
  for (int control = 0; control < kControls; ++control) {
    // Held to the end: the range covers the last step's start and no step after it.
    if (heldSince_[control] >= 0.0) {
      WriteRange(control, heldSince_[control],
                 std::max(heldSince_[control], endTime - 0.25 * step_));
    }
    heldSince_[control] = -1.0;
  }
  // The last step's time, so a replay runs exactly as many steps.
  std::fprintf(file_.Stream(), "End:%.6f\n", std::max(0.0, endTime - 0.75 * step_));
  file_.Close();
}

}  // namespace engine
