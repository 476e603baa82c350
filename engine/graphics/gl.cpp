#include "engine/graphics/gl.h"

#include <stdexcept>
#include <string>

#define ENGINE_GL_DEFINE(UPPER, Name) PFNGL##UPPER##PROC engine_gl##Name = nullptr;
ENGINE_GL_FUNCTIONS(ENGINE_GL_DEFINE)
ENGINE_GL_OPTIONAL_FUNCTIONS(ENGINE_GL_DEFINE)
#undef ENGINE_GL_DEFINE

namespace engine {

void LoadGlFunctions(GlProcLoader loader) {
  std::string missing;
#define ENGINE_GL_LOAD_REQUIRED(UPPER, Name)                                  \
  engine_gl##Name = reinterpret_cast<PFNGL##UPPER##PROC>(loader("gl" #Name)); \
  if (!engine_gl##Name) missing += (missing.empty() ? "" : ", ") + std::string("gl" #Name);
#define ENGINE_GL_LOAD_OPTIONAL(UPPER, Name) \
  engine_gl##Name = reinterpret_cast<PFNGL##UPPER##PROC>(loader("gl" #Name));
  ENGINE_GL_FUNCTIONS(ENGINE_GL_LOAD_REQUIRED)
  ENGINE_GL_OPTIONAL_FUNCTIONS(ENGINE_GL_LOAD_OPTIONAL)
#undef ENGINE_GL_LOAD_REQUIRED
#undef ENGINE_GL_LOAD_OPTIONAL
  if (!missing.empty()) {
    throw std::runtime_error("OpenGL 3.3 entry points not found: " + missing);
  }
}

bool GlHasDebugOutput() {
  return engine_glDebugMessageCallback != nullptr && engine_glDebugMessageControl != nullptr;
}

std::string GlErrorString() {
  std::string errors;
  for (int guard = 0; guard < 16; ++guard) {
    const GLenum error = engine_glGetError();
    if (error == GL_NO_ERROR) break;
    const char* name = "unknown GL error";
    switch (error) {
      case GL_INVALID_ENUM:
        name = "GL_INVALID_ENUM";
        break;
      case GL_INVALID_VALUE:
        name = "GL_INVALID_VALUE";
        break;
      case GL_INVALID_OPERATION:
        name = "GL_INVALID_OPERATION";
        break;
      case GL_INVALID_FRAMEBUFFER_OPERATION:
        name = "GL_INVALID_FRAMEBUFFER_OPERATION";
        break;
      case GL_OUT_OF_MEMORY:
        name = "GL_OUT_OF_MEMORY";
        break;
    }
    errors += (errors.empty() ? "" : ", ") + std::string(name);
  }
  return errors;
}

}  // namespace engine
