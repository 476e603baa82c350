#include "engine/graphics/graphics_device.h"

#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "engine/graphics/gl.h"
#include "engine/graphics/gl_error_check.h"
#include "engine/graphics/graphics_backends.h"

namespace engine {
namespace {

void APIENTRY PrintDebugMessage(GLenum source, GLenum type, GLuint id, GLenum severity,
                                GLsizei length, const GLchar* message, const void* user) {
  // `user` is non-null when debug output was asked for; otherwise only errors are reported.
  // Shader compile errors come back through the info log and ShaderProgram throws on them; they
  // are not API misuse, so they are not counted.
  const bool error = type == GL_DEBUG_TYPE_ERROR;
  if (error && source != GL_DEBUG_SOURCE_SHADER_COMPILER) NoteGlDebugError(message);
  if (!error && (!user || severity == GL_DEBUG_SEVERITY_NOTIFICATION)) return;
  std::fprintf(stderr, "GL debug: %s\n", message);
}

}  // namespace

const char* BackendName(Backend backend) {
  switch (backend) {
    case Backend::kAuto:
      return "auto";
    case Backend::kGlfw:
      return "glfw";
    case Backend::kEgl:
      return "egl";
    case Backend::kOsmesa:
      return "osmesa";
  }
  return "?";
}

bool ParseBackend(const std::string& text, Backend* backend) {
  if (text == "glfw")
    *backend = Backend::kGlfw;
  else if (text == "egl")
    *backend = Backend::kEgl;
  else if (text == "osmesa")
    *backend = Backend::kOsmesa;
  else
    return false;
  return true;
}

std::unique_ptr<GraphicsDevice> GraphicsDevice::Create(const DeviceSettings& settings) {
  switch (settings.backend) {
    case Backend::kGlfw:
      if (settings.headless) throw std::runtime_error("the glfw backend cannot run headless");
      return CreateGlfwDevice(settings);
    case Backend::kEgl:
      return CreateEglDevice(settings);
    case Backend::kOsmesa:
      return CreateOsmesaDevice(settings);
    case Backend::kAuto:
      break;
  }
  if (!settings.headless) return CreateGlfwDevice(settings);
  // The first headless backend that works: EGL first, OSMesa as the fallback.
  std::string failures;
  try {
    return CreateEglDevice(settings);
  } catch (const std::exception& error) {
    failures = error.what();
  }
  try {
    return CreateOsmesaDevice(settings);
  } catch (const std::exception& error) {
    failures += std::string("; ") + error.what();
  }
  throw std::runtime_error("no headless backend could create a GL 3.3 core context: " + failures);
}

void GraphicsDevice::InitializeGl(void* (*loader)(const char*), bool debugOutput) {
  LoadGlFunctions(loader);
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 33) {
    throw std::runtime_error(std::string(BackendName(backend_)) + ": got OpenGL " +
                             std::to_string(major) + "." + std::to_string(minor) +
                             ", need 3.3 core");
  }
  // Error checks (debug builds, tests) also want the callback, to count errors as they happen.
  if ((debugOutput || GlErrorChecksEnabled()) && GlHasDebugOutput()) {
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    static const bool kPrintAll = true;
    glDebugMessageCallback(PrintDebugMessage, debugOutput ? &kPrintAll : nullptr);
  }
  glGetError();  // a fresh context may report loader probing; start clean
}

std::string GraphicsDevice::Renderer() const {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(renderer ? renderer : "?") + " (" + (version ? version : "?") + ")";
}

bool GraphicsDevice::IsSoftwareRenderer() const {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  if (!renderer) return false;
  for (const char* name : {"llvmpipe", "softpipe", "swrast", "Software Rasterizer"}) {
    if (std::strstr(renderer, name)) return true;
  }
  return false;
}

Image GraphicsDevice::ReadPixels() const {
  Image image;
  image.width = width_ > 0 ? width_ : 1;
  image.height = height_ > 0 ? height_ : 1;
  image.rgba.resize(static_cast<size_t>(image.width) * image.height * 4);
  PrepareRead();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, ReadFramebuffer());
  if (ReadFramebuffer() == 0) glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  // GL's rows start at the bottom; PNG's at the top.
  const size_t stride = static_cast<size_t>(image.width) * 4;
  std::vector<uint8_t> row(stride);
  for (int y = 0; y < image.height / 2; ++y) {
    uint8_t* top = &image.rgba[y * stride];
    uint8_t* bottom = &image.rgba[(image.height - 1 - y) * stride];
    std::memcpy(row.data(), top, stride);
    std::memcpy(top, bottom, stride);
    std::memcpy(bottom, row.data(), stride);
  }
  for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;  // screenshots are opaque
  return image;
}

}  // namespace engine
