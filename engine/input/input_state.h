#pragma once
// InputState: what the player holds and did this update step: keys, mouse and one gamepad.
//
// Every source writes through the same setters: the GLFW callbacks (GlfwInput) and the scripted
// input of headless runs (InputScript). Games read Down() for held keys and Pressed() for the
// steps where a key went down; EndStep() closes a step: it remembers this step's keys for the next
// edge test and clears the mouse deltas and the wheel. Plain arrays, no allocation.

#include <array>

#include <glm/glm.hpp>

#include "engine/input/keys.h"

namespace engine {

struct GamepadState {
  bool connected = false;
  glm::vec2 leftStick{0.0f};   // x right, y forward (up on the stick); dead zone applied
  glm::vec2 rightStick{0.0f};  // x right, y up
  bool run = false;            // a shoulder button or a pressed-in left stick
  bool action = false;         // the south face button
};

class InputState {
 public:
  void SetKey(Key key, bool down) { down_[Index(key)] = down; }
  bool Down(Key key) const { return down_[Index(key)]; }
  bool Pressed(Key key) const { return down_[Index(key)] && !previous_[Index(key)]; }

  // Mouse position in window pixels; motion accumulates into the step's delta.
  void SetMousePosition(const glm::vec2& position);
  void SetMouseButton(int button, bool down);  // 0 left, 1 right, 2 middle
  void AddWheel(float steps) {
    wheel_ += steps;
    frameWheel_ += steps;
  }
  bool MouseDown(int button) const { return button >= 0 && button < 3 && mouseButtons_[button]; }
  glm::vec2 MousePosition() const { return mousePosition_; }
  glm::vec2 MouseDelta() const { return mouseDelta_; }
  float Wheel() const { return wheel_; }  // this update step's wheel steps
  // Wheel steps since the last EndFrame(), for what runs once per drawn frame (a UI panel).
  float FrameWheel() const { return frameWheel_; }

  GamepadState& Gamepad() { return gamepad_; }
  const GamepadState& Gamepad() const { return gamepad_; }

  // Call once at the end of each update step, and EndFrame() once after each drawn frame.
  void EndStep();
  void EndFrame() { frameWheel_ = 0.0f; }
  // Releases everything (focus loss, tests).
  void Clear();

 private:
  static int Index(Key key) { return static_cast<int>(key); }

  std::array<bool, kKeyCount> down_{};
  std::array<bool, kKeyCount> previous_{};
  std::array<bool, 3> mouseButtons_{};
  glm::vec2 mousePosition_{0.0f};
  glm::vec2 mouseDelta_{0.0f};
  bool mouseKnown_ = false;
  float wheel_ = 0.0f;
  float frameWheel_ = 0.0f;
  GamepadState gamepad_;
};

}  // namespace engine
