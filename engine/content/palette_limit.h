#pragma once
// The one definition of how many bones a skinned draw can use. The engine passes it to GLSL as
// MAX_BONES when it compiles the animated-model effect, and the content compiler refuses models
// with more bones, so the C++ and shader limits cannot drift apart.

namespace engine {

constexpr int kMaxPaletteBones = 1024;

}  // namespace engine
