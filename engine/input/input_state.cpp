#include "engine/input/input_state.h"

namespace engine {

void InputState::SetMousePosition(const glm::vec2& position) {
  // The first report only sets the origin, so the cursor's start position is not a jump.
  if (mouseKnown_) mouseDelta_ += position - mousePosition_;
  mousePosition_ = position;
  mouseKnown_ = true;
}

void InputState::SetMouseButton(int button, bool down) {
  if (button >= 0 && button < 3) Change(mouseButtons_[button], mousePresses_[button], down);
}

void InputState::EndStep() {
  for (uint8_t& presses : keyPresses_) presses -= presses > 0 ? 1 : 0;
  for (uint8_t& presses : mousePresses_) presses -= presses > 0 ? 1 : 0;
  mouseDelta_ = glm::vec2(0.0f);
  wheel_ = 0.0f;
}

void InputState::Clear() {
  down_.fill(false);
  keyPresses_.fill(0);
  mouseButtons_.fill(false);
  mousePresses_.fill(0);
  mouseDelta_ = glm::vec2(0.0f);
  wheel_ = 0.0f;
  frameWheel_ = 0.0f;
  gamepad_ = GamepadState{};
}

}  // namespace engine
