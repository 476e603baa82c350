#pragma once
// GlfwInput: feeds a window's keyboard, mouse and gamepad into an InputState.
//
// Keyboard and mouse arrive through GLFW callbacks (installed on construction, removed on
// destruction); the first gamepad GLFW knows is polled by PollGamepad(), once per frame. Keys map
// to engine::Key; both Shift keys count as Shift. Losing focus releases every key, so nothing
// stays stuck down.

struct GLFWwindow;

namespace engine {

class InputState;

class GlfwInput {
 public:
  GlfwInput(GLFWwindow* window, InputState* input);
  ~GlfwInput();
  GlfwInput(const GlfwInput&) = delete;
  GlfwInput& operator=(const GlfwInput&) = delete;

  void PollGamepad();

 private:
  static void OnKey(GLFWwindow* window, int key, int scancode, int action, int mods);
  static void OnMouseButton(GLFWwindow* window, int button, int action, int mods);
  static void OnCursor(GLFWwindow* window, double x, double y);
  static void OnScroll(GLFWwindow* window, double x, double y);
  static void OnFocus(GLFWwindow* window, int focused);

  GLFWwindow* window_;
  InputState* input_;
};

}  // namespace engine
