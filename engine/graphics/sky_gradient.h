#pragma once
// SkyGradient: the background, a vertical colour gradient from the horizon to the zenith (and a
// darker band below the horizon), drawn as one full-screen triangle at the far
// plane after the opaque scene, so the depth test leaves it only the pixels nothing else covered.

#include <glm/glm.hpp>

#include "engine/graphics/shader_program.h"

namespace engine {

class SkyGradient {
 public:
  SkyGradient();
  ~SkyGradient();
  SkyGradient(const SkyGradient&) = delete;
  SkyGradient& operator=(const SkyGradient&) = delete;

  glm::vec3 zenith{0.25f, 0.45f, 0.8f};
  glm::vec3 horizon{0.78f, 0.86f, 0.93f};
  glm::vec3 ground{0.35f, 0.4f, 0.35f};

  void Draw(const glm::mat4& view, const glm::mat4& projection);

 private:
  ShaderProgram program_;
  int inverseViewProjection_, zenith_, horizon_, ground_;
  unsigned vao_ = 0;
};

}  // namespace engine
