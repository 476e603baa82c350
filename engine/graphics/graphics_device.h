#pragma once
// GraphicsDevice: an OpenGL 3.3 core context and the surface it draws to.
//
// Three backends come from one build and are chosen at run time: a GLFW window, EGL surfaceless
// (headless, the default headless choice) and OSMesa (headless). Headless devices draw into an
// offscreen framebuffer object of the requested size; ReadPixels() returns the last frame top row
// first in every case. GL entry points are loaded through the backend's own GetProcAddress.

#include <memory>
#include <string>

#include "engine/content/image.h"

struct GLFWwindow;

namespace engine {

enum class Backend { kAuto, kGlfw, kEgl, kOsmesa };

const char* BackendName(Backend backend);
// Parses "glfw", "egl" or "osmesa"; returns false for anything else.
bool ParseBackend(const std::string& text, Backend* backend);

struct DeviceSettings {
  Backend backend = Backend::kAuto;  // kAuto: the window, or the first headless backend that works
  bool headless = false;
  int width = 1280;
  int height = 720;
  std::string title = "walker";
  bool vsync = true;
  bool resizable = true;
  bool debugContext = false;  // KHR_debug output; errors are reported on stderr
  // Samples per pixel of a window's frame. Negative picks per renderer: 4 on a GPU, where
  // multisampling is nearly free, and none on a software renderer, where it multiplies the cost
  // of every covered pixel. Headless frames are never multisampled, so screenshots stay stable.
  int msaaSamples = -1;
};

class GraphicsDevice {
 public:
  // Creates the context and makes it current. Throws std::runtime_error with a message naming the
  // backend and the GL version asked for, or suggesting --headless when there is no display.
  static std::unique_ptr<GraphicsDevice> Create(const DeviceSettings& settings);

  virtual ~GraphicsDevice() = default;

  Backend GetBackend() const { return backend_; }
  bool IsHeadless() const { return backend_ != Backend::kGlfw; }
  // The drawable size in pixels; 0x0 while a window is minimised.
  int Width() const { return width_; }
  int Height() const { return height_; }
  std::string Renderer() const;  // GL_RENDERER and GL_VERSION
  // True when GL_RENDERER names one of Mesa's CPU rasterisers (llvmpipe, softpipe, swrast).
  bool IsSoftwareRenderer() const;
  // Samples per pixel of the frame's target (0: single-sampled).
  virtual int Samples() const { return 0; }

  // Binds the frame's target framebuffer and sets the viewport to the drawable size.
  virtual void BeginFrame() = 0;
  // Shows the frame (swaps the window's buffers; a no-op headless).
  virtual void Present() = 0;
  // Pumps window events; returns false once the window was asked to close.
  virtual bool PollEvents() { return true; }
  // Resizes a headless target; windows resize themselves.
  virtual void ResizeOffscreen(int width, int height) {}
  virtual GLFWwindow* Window() const { return nullptr; }

  // The current contents of the frame's target, top row first.
  Image ReadPixels() const;

 protected:
  explicit GraphicsDevice(Backend backend) : backend_(backend) {}
  void SetSize(int width, int height) {
    width_ = width;
    height_ = height;
  }
  // Loads GL functions through `loader` and checks the context is at least GL 3.3.
  void InitializeGl(void* (*loader)(const char*), bool debugOutput);
  virtual unsigned ReadFramebuffer() const { return 0; }
  // Makes the frame readable from ReadFramebuffer(): a multisampled frame is resolved first.
  virtual void PrepareRead() const {}

 private:
  Backend backend_;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace engine
