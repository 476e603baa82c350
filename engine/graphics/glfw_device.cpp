// The windowed backend: a resizable GLFW window with a GL 3.3 core context.

#include <cstdlib>
#include <stdexcept>
#include <string>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "engine/graphics/gl.h"
#include "engine/graphics/graphics_backends.h"

namespace engine {
namespace {

std::string glfwLastError;

void RecordGlfwError(int code, const char* description) {
  glfwLastError = description;
}

void* GlfwProc(const char* name) {
  return reinterpret_cast<void*>(glfwGetProcAddress(name));
}

class GlfwDevice final : public GraphicsDevice {
 public:
  explicit GlfwDevice(const DeviceSettings& settings) : GraphicsDevice(Backend::kGlfw) {
    glfwSetErrorCallback(RecordGlfwError);
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((!display || !*display) && (!wayland || !*wayland)) {
      throw std::runtime_error(
          "glfw: no display found (DISPLAY and WAYLAND_DISPLAY are unset); run with --headless to "
          "render offscreen");
    }
    if (!glfwInit()) {
      throw std::runtime_error("glfw: cannot initialise (" + glfwLastError +
                               "); run with --headless to render offscreen");
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, settings.debugContext ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_RESIZABLE, settings.resizable ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_SAMPLES, 4);
    window_ =
        glfwCreateWindow(settings.width, settings.height, settings.title.c_str(), nullptr, nullptr);
    if (!window_) {
      glfwTerminate();
      throw std::runtime_error("glfw: cannot create a window with an OpenGL 3.3 core context (" +
                               glfwLastError + ")");
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(settings.vsync ? 1 : 0);
    InitializeGl(GlfwProc, settings.debugContext);
    UpdateSize();
  }

  ~GlfwDevice() override {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }

  void BeginFrame() override {
    UpdateSize();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, Width(), Height());
  }

  void Present() override { glfwSwapBuffers(window_); }

  bool PollEvents() override {
    glfwPollEvents();
    return !glfwWindowShouldClose(window_);
  }

  GLFWwindow* Window() const override { return window_; }

 private:
  void UpdateSize() {
    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    SetSize(width, height);
  }

  GLFWwindow* window_ = nullptr;
};

}  // namespace

std::unique_ptr<GraphicsDevice> CreateGlfwDevice(const DeviceSettings& settings) {
  return std::make_unique<GlfwDevice>(settings);
}

}  // namespace engine
