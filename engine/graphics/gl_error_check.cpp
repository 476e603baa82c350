#include "engine/graphics/gl_error_check.h"

#include <atomic>
#include <cstring>
#include <stdexcept>

#include "engine/graphics/gl.h"

namespace engine {
namespace {

#ifdef NDEBUG
std::atomic<bool> checksEnabled{false};
#else
std::atomic<bool> checksEnabled{true};
#endif
std::atomic<size_t> debugErrors{0};
size_t debugErrorsAtLastCheck = 0;
char lastDebugError[512] = {};

}  // namespace

void SetGlErrorChecks(bool enabled) {
  checksEnabled = enabled;
}
bool GlErrorChecksEnabled() {
  return checksEnabled;
}

void NoteGlDebugError(const char* message) {
  ++debugErrors;
  std::strncpy(lastDebugError, message ? message : "", sizeof(lastDebugError) - 1);
}

size_t GlDebugErrorCount() {
  return debugErrors;
}
std::string LastGlDebugError() {
  return lastDebugError;
}
void ResetGlDebugErrors() {
  debugErrors = 0;
  debugErrorsAtLastCheck = 0;
  lastDebugError[0] = '\0';
}

void CheckGlErrors(const char* pass) {
  if (!checksEnabled) return;
  std::string errors = GlErrorString();
  const size_t seen = debugErrors;
  if (seen != debugErrorsAtLastCheck) {
    errors += (errors.empty() ? "" : "; ") + std::string("KHR_debug: ") + lastDebugError;
    debugErrorsAtLastCheck = seen;
  }
  if (!errors.empty())
    throw std::runtime_error(std::string("GL error after ") + pass + ": " + errors);
}

}  // namespace engine
