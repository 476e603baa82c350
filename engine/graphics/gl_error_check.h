#pragma once
// GL error checks: a cheap way to make any GL error fail loudly in debug builds and in tests.
//
// Two sources feed it. KHR_debug: when checks are on, the device installs a debug callback that
// counts every message of type GL_DEBUG_TYPE_ERROR (except the shader compiler's: ShaderProgram
// reports those itself) and keeps the last one's text (a plain counter and a fixed buffer, so the
// callback never allocates). glGetError: CheckGlErrors("pass") drains
// it after a render pass and throws std::runtime_error naming the pass and the errors. Checks are
// on by default in debug builds (no NDEBUG) and off in release, where CheckGlErrors costs one
// branch; tests switch them on with SetGlErrorChecks(true) before creating a device.

#include <cstddef>
#include <string>

namespace engine {

void SetGlErrorChecks(bool enabled);
bool GlErrorChecksEnabled();

// Throws std::runtime_error("GL error after PASS: ...") when checks are on and glGetError reports
// anything, or when the debug callback has counted errors since the last check. Needs a current
// context.
void CheckGlErrors(const char* pass);

// KHR_debug error messages seen since start (or the last reset), and the last one's text.
size_t GlDebugErrorCount();
std::string LastGlDebugError();
void ResetGlDebugErrors();

// Called by the device's KHR_debug callback for every error-type message.
void NoteGlDebugError(const char* message);

}  // namespace engine
