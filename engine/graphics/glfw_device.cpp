// The windowed backend: a resizable GLFW window with a GL 3.3 core context. The window's own
// framebuffer is single-sampled; when multisampling is chosen (DeviceSettings::msaaSamples, by
// default only on a GPU) frames draw into a multisampled target that Present resolves into it.
// The choice needs GL_RENDERER, which is known only once the context exists.

#include <cstdlib>
#include <stdexcept>
#include <string>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "engine/graphics/gl.h"
#include "engine/graphics/graphics_backends.h"
#include "engine/graphics/offscreen_target.h"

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
    glfwWindowHint(GLFW_SAMPLES, 0);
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
    samples_ = settings.msaaSamples >= 0 ? settings.msaaSamples : (IsSoftwareRenderer() ? 0 : 4);
    GLint maxSamples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    if (samples_ > maxSamples) samples_ = maxSamples;
    if (samples_ == 1) samples_ = 0;
    UpdateSize();
  }

  ~GlfwDevice() override {
    multisampled_.reset();  // while the context is current
    glfwDestroyWindow(window_);
    glfwTerminate();
  }

  void BeginFrame() override {
    UpdateSize();
    if (samples_ > 0 && (!multisampled_ || multisampled_->Width() != Width() ||
                         multisampled_->Height() != Height())) {
      if (!multisampled_) multisampled_ = std::make_unique<OffscreenTarget>();
      multisampled_->Resize(Width(), Height(), samples_);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, multisampled_ ? multisampled_->Framebuffer() : 0);
    glViewport(0, 0, Width(), Height());
  }

  void Present() override {
    PrepareRead();
    glfwSwapBuffers(window_);
  }

  int Samples() const override { return samples_; }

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

  void PrepareRead() const override {
    if (multisampled_) multisampled_->BlitColorTo(0);
  }

  GLFWwindow* window_ = nullptr;
  int samples_ = 0;
  std::unique_ptr<OffscreenTarget> multisampled_;
};

}  // namespace

std::unique_ptr<GraphicsDevice> CreateGlfwDevice(const DeviceSettings& settings) {
  return std::make_unique<GlfwDevice>(settings);
}

}  // namespace engine
