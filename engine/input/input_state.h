#pragma once
// InputState: what the player holds and did this update step: keys, mouse and one gamepad.
//
// Every source writes through the same setters: the GLFW callbacks (GlfwInput) and the scripted
// input of headless runs (InputScript). Each key and mouse button keeps its current state and a
// small count of presses (up-to-down changes) not yet seen by an update step. Pressed() is true
// while a press is pending; EndStep() closes a step and retires one pending press per key, so each
// press is seen by exactly one step whatever the frame time: a tap that goes down and up between
// two polls of a slow frame is still seen, and a key held across a frame's catch-up steps is
// pressed once. Down() counts a pending press as held, so such a tap also acts for one step.
// EndStep() also clears the mouse deltas and the wheel. Plain arrays, no allocation.

#include <array>
#include <cstdint>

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
  void SetKey(Key key, bool down) { Change(down_[Index(key)], keyPresses_[Index(key)], down); }
  bool Down(Key key) const { return down_[Index(key)] || keyPresses_[Index(key)] > 0; }
  bool Pressed(Key key) const { return keyPresses_[Index(key)] > 0; }
  // The key itself, without a pending tap: what an input record needs to tell a hold from a tap.
  bool Held(Key key) const { return down_[Index(key)]; }

  // Mouse position in window pixels; motion accumulates into the step's delta.
  void SetMousePosition(const glm::vec2& position);
  void SetMouseButton(int button, bool down);  // 0 left, 1 right, 2 middle
  // A motion from a script or record: moves the position and adds to the step's delta.
  void AddMouseMotion(const glm::vec2& delta) {
    mousePosition_ += delta;
    mouseDelta_ += delta;
    mouseKnown_ = true;
  }
  void AddWheel(float steps) {
    wheel_ += steps;
    frameWheel_ += steps;
  }
  bool MouseDown(int button) const {
    return button >= 0 && button < 3 && (mouseButtons_[button] || mousePresses_[button] > 0);
  }
  bool MousePressed(int button) const {
    return button >= 0 && button < 3 && mousePresses_[button] > 0;
  }
  bool MouseHeld(int button) const { return button >= 0 && button < 3 && mouseButtons_[button]; }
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
  // More presses than this between two steps are dropped: nobody taps a key eight times in a frame.
  static constexpr uint8_t kMaxPendingPresses = 8;
  static int Index(Key key) { return static_cast<int>(key); }
  static void Change(bool& state, uint8_t& presses, bool down) {
    if (down && !state && presses < kMaxPendingPresses) ++presses;
    state = down;
  }

  std::array<bool, kKeyCount> down_{};
  std::array<uint8_t, kKeyCount> keyPresses_{};
  std::array<bool, 3> mouseButtons_{};
  std::array<uint8_t, 3> mousePresses_{};
  glm::vec2 mousePosition_{0.0f};
  glm::vec2 mouseDelta_{0.0f};
  bool mouseKnown_ = false;
  float wheel_ = 0.0f;
  float frameWheel_ = 0.0f;
  GamepadState gamepad_;
};

}  // namespace engine
