#include "engine/input/glfw_input.h"

#include <cmath>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "engine/input/input_state.h"

namespace engine {
namespace {

bool MapKey(int glfwKey, Key* key) {
  switch (glfwKey) {
    case GLFW_KEY_W:
      *key = Key::kW;
      return true;
    case GLFW_KEY_A:
      *key = Key::kA;
      return true;
    case GLFW_KEY_S:
      *key = Key::kS;
      return true;
    case GLFW_KEY_D:
      *key = Key::kD;
      return true;
    case GLFW_KEY_Q:
      *key = Key::kQ;
      return true;
    case GLFW_KEY_C:
      *key = Key::kC;
      return true;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT:
      *key = Key::kMinus;
      return true;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD:
      *key = Key::kEqual;
      return true;
    case GLFW_KEY_E:
      *key = Key::kE;
      return true;
    case GLFW_KEY_T:
      *key = Key::kT;
      return true;
    case GLFW_KEY_M:
      *key = Key::kM;
      return true;
    case GLFW_KEY_N:
      *key = Key::kN;
      return true;
    case GLFW_KEY_UP:
      *key = Key::kUp;
      return true;
    case GLFW_KEY_DOWN:
      *key = Key::kDown;
      return true;
    case GLFW_KEY_LEFT:
      *key = Key::kLeft;
      return true;
    case GLFW_KEY_RIGHT:
      *key = Key::kRight;
      return true;
    case GLFW_KEY_LEFT_SHIFT:
    case GLFW_KEY_RIGHT_SHIFT:
      *key = Key::kShift;
      return true;
    case GLFW_KEY_SPACE:
      *key = Key::kSpace;
      return true;
    case GLFW_KEY_ESCAPE:
      *key = Key::kEscape;
      return true;
    case GLFW_KEY_P:
      *key = Key::kP;
      return true;
    case GLFW_KEY_F1:
      *key = Key::kF1;
      return true;
    case GLFW_KEY_F12:
      *key = Key::kF12;
      return true;
    case GLFW_KEY_1:
      *key = Key::k1;
      return true;
    case GLFW_KEY_2:
      *key = Key::k2;
      return true;
    case GLFW_KEY_3:
      *key = Key::k3;
      return true;
    case GLFW_KEY_4:
      *key = Key::k4;
      return true;
    case GLFW_KEY_G:
      *key = Key::kG;
      return true;
    case GLFW_KEY_R:
      *key = Key::kR;
      return true;
    case GLFW_KEY_5:
      *key = Key::k5;
      return true;
    default:
      return false;
  }
}

InputState* StateOf(GLFWwindow* window) {
  return static_cast<InputState*>(glfwGetWindowUserPointer(window));
}

float DeadZone(float value) {
  constexpr float kDead = 0.15f;
  if (std::fabs(value) < kDead) return 0.0f;
  return (value - std::copysign(kDead, value)) / (1.0f - kDead);
}

}  // namespace

GlfwInput::GlfwInput(GLFWwindow* window, InputState* input) : window_(window), input_(input) {
  glfwSetWindowUserPointer(window_, input_);
  glfwSetKeyCallback(window_, OnKey);
  glfwSetMouseButtonCallback(window_, OnMouseButton);
  glfwSetCursorPosCallback(window_, OnCursor);
  glfwSetScrollCallback(window_, OnScroll);
  glfwSetWindowFocusCallback(window_, OnFocus);
}

GlfwInput::~GlfwInput() {
  glfwSetKeyCallback(window_, nullptr);
  glfwSetMouseButtonCallback(window_, nullptr);
  glfwSetCursorPosCallback(window_, nullptr);
  glfwSetScrollCallback(window_, nullptr);
  glfwSetWindowFocusCallback(window_, nullptr);
  glfwSetWindowUserPointer(window_, nullptr);
}

void GlfwInput::PollGamepad() {
  GamepadState& pad = input_->Gamepad();
  GLFWgamepadstate state;
  if (!glfwJoystickIsGamepad(GLFW_JOYSTICK_1) || !glfwGetGamepadState(GLFW_JOYSTICK_1, &state)) {
    pad = GamepadState{};
    return;
  }
  pad.connected = true;
  // GLFW's stick y axes point down; the game wants forward/up positive.
  pad.leftStick = {DeadZone(state.axes[GLFW_GAMEPAD_AXIS_LEFT_X]),
                   -DeadZone(state.axes[GLFW_GAMEPAD_AXIS_LEFT_Y])};
  pad.rightStick = {DeadZone(state.axes[GLFW_GAMEPAD_AXIS_RIGHT_X]),
                    -DeadZone(state.axes[GLFW_GAMEPAD_AXIS_RIGHT_Y])};
  pad.run = state.buttons[GLFW_GAMEPAD_BUTTON_LEFT_BUMPER] == GLFW_PRESS ||
            state.buttons[GLFW_GAMEPAD_BUTTON_LEFT_THUMB] == GLFW_PRESS ||
            state.axes[GLFW_GAMEPAD_AXIS_RIGHT_TRIGGER] > 0.3f;
  pad.action = state.buttons[GLFW_GAMEPAD_BUTTON_A] == GLFW_PRESS;
}

void GlfwInput::OnKey(GLFWwindow* window, int glfwKey, int, int action, int) {
  Key key;
  if (action == GLFW_REPEAT || !MapKey(glfwKey, &key)) return;
  if (InputState* state = StateOf(window)) state->SetKey(key, action == GLFW_PRESS);
}

void GlfwInput::OnMouseButton(GLFWwindow* window, int button, int action, int) {
  if (InputState* state = StateOf(window)) state->SetMouseButton(button, action == GLFW_PRESS);
}

void GlfwInput::OnCursor(GLFWwindow* window, double x, double y) {
  if (InputState* state = StateOf(window)) {
    state->SetMousePosition(glm::vec2(static_cast<float>(x), static_cast<float>(y)));
  }
}

void GlfwInput::OnScroll(GLFWwindow* window, double, double y) {
  if (InputState* state = StateOf(window)) state->AddWheel(static_cast<float>(y));
}

void GlfwInput::OnFocus(GLFWwindow* window, int focused) {
  if (InputState* state = StateOf(window); state && !focused) state->Clear();
}

}  // namespace engine
