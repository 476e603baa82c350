// The OSMesa backend: Mesa's off-screen software context. libOSMesa is opened at run time, so the
// engine still starts (and EGL still works) on systems whose Mesa no longer ships OSMesa. Drawing
// goes to the engine's offscreen framebuffer; OSMesa's own buffer is only a 1x1 placeholder.

#include <dlfcn.h>

#include <stdexcept>
#include <string>

#include "engine/graphics/gl.h"
#include "engine/graphics/graphics_backends.h"
#include "engine/graphics/offscreen_target.h"

namespace engine {
namespace {

// The few values and signatures of GL/osmesa.h this backend needs; that header pulls in GL/gl.h,
// which would clash with the engine's loader.
constexpr int kOsmesaFormat = 0x22;
constexpr int kOsmesaRgba = 0x1908;
constexpr int kOsmesaDepthBits = 0x30;
constexpr int kOsmesaStencilBits = 0x31;
constexpr int kOsmesaAccumBits = 0x32;
constexpr int kOsmesaProfile = 0x33;
constexpr int kOsmesaCoreProfile = 0x34;
constexpr int kOsmesaContextMajorVersion = 0x36;
constexpr int kOsmesaContextMinorVersion = 0x37;

using OsmesaContext = void*;
using CreateContextAttribsFn = OsmesaContext (*)(const int*, OsmesaContext);
using MakeCurrentFn = unsigned char (*)(OsmesaContext, void*, unsigned, int, int);
using DestroyContextFn = void (*)(OsmesaContext);
using GetProcAddressFn = void* (*)(const char*);

GetProcAddressFn osmesaGetProcAddress = nullptr;

void* OsmesaProc(const char* name) {
  return osmesaGetProcAddress(name);
}

class OsmesaDevice final : public OffscreenDevice {
 public:
  explicit OsmesaDevice(const DeviceSettings& settings) : OffscreenDevice(Backend::kOsmesa) {
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"}) {
      library_ = dlopen(name, RTLD_NOW | RTLD_LOCAL);
      if (library_) break;
    }
    if (!library_) {
      throw std::runtime_error(
          "osmesa: libOSMesa is not installed (Debian: libosmesa6); cannot "
          "create an OpenGL 3.3 core context");
    }
    auto createContext =
        reinterpret_cast<CreateContextAttribsFn>(dlsym(library_, "OSMesaCreateContextAttribs"));
    makeCurrent_ = reinterpret_cast<MakeCurrentFn>(dlsym(library_, "OSMesaMakeCurrent"));
    destroyContext_ = reinterpret_cast<DestroyContextFn>(dlsym(library_, "OSMesaDestroyContext"));
    osmesaGetProcAddress =
        reinterpret_cast<GetProcAddressFn>(dlsym(library_, "OSMesaGetProcAddress"));
    if (!createContext || !makeCurrent_ || !destroyContext_ || !osmesaGetProcAddress) {
      Fail("libOSMesa lacks OSMesaCreateContextAttribs (needs Mesa 12 or later)");
    }
    const int attributes[] = {kOsmesaFormat,
                              kOsmesaRgba,
                              kOsmesaDepthBits,
                              24,
                              kOsmesaStencilBits,
                              8,
                              kOsmesaAccumBits,
                              0,
                              kOsmesaProfile,
                              kOsmesaCoreProfile,
                              kOsmesaContextMajorVersion,
                              3,
                              kOsmesaContextMinorVersion,
                              3,
                              0};
    context_ = createContext(attributes, nullptr);
    if (!context_) Fail("cannot create an OpenGL 3.3 core context");
    if (!makeCurrent_(context_, placeholder_, GL_UNSIGNED_BYTE, 1, 1)) {
      Fail("cannot make the context current");
    }
    InitializeGl(OsmesaProc, settings.debugContext);
    ResizeOffscreen(settings.width, settings.height);
  }

  ~OsmesaDevice() override {
    ReleaseTarget();
    if (context_) destroyContext_(context_);
    // libOSMesa stays loaded: unloading Mesa's driver while its threads wind down is unsafe.
  }

 private:
  [[noreturn]] void Fail(const std::string& problem) {
    if (context_ && destroyContext_) destroyContext_(context_);
    context_ = nullptr;
    throw std::runtime_error("osmesa: " + problem + " (asked for OpenGL 3.3 core)");
  }

  void* library_ = nullptr;
  OsmesaContext context_ = nullptr;
  MakeCurrentFn makeCurrent_ = nullptr;
  DestroyContextFn destroyContext_ = nullptr;
  unsigned char placeholder_[4] = {};
};

}  // namespace

std::unique_ptr<GraphicsDevice> CreateOsmesaDevice(const DeviceSettings& settings) {
  return std::make_unique<OsmesaDevice>(settings);
}

}  // namespace engine
