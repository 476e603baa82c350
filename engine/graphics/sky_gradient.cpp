#include "engine/graphics/sky_gradient.h"

#include <glm/gtc/type_ptr.hpp>

#include "engine/graphics/gl.h"

namespace engine {

SkyGradient::SkyGradient() : program_("sky_gradient.vert", "sky_gradient.frag") {
  inverseViewProjection_ = program_.Location("matInverseVP");
  zenith_ = program_.Location("zenithColor");
  horizon_ = program_.Location("horizonColor");
  ground_ = program_.Location("groundColor");
  glGenVertexArrays(1, &vao_);  // the core profile needs a bound VAO even without attributes
}

SkyGradient::~SkyGradient() {
  glDeleteVertexArrays(1, &vao_);
}

void SkyGradient::Draw(const glm::mat4& view, const glm::mat4& projection) {
  // The view's translation does not change directions; dropping it keeps the inverse well-behaved.
  glm::mat4 rotationOnly = view;
  rotationOnly[3] = glm::vec4(0, 0, 0, 1);
  const glm::mat4 inverse = glm::inverse(projection * rotationOnly);
  program_.Use();
  glUniformMatrix4fv(inverseViewProjection_, 1, GL_FALSE, glm::value_ptr(inverse));
  glUniform3fv(zenith_, 1, glm::value_ptr(zenith));
  glUniform3fv(horizon_, 1, glm::value_ptr(horizon));
  glUniform3fv(ground_, 1, glm::value_ptr(ground));
  // At the far plane with LEQUAL: only pixels nothing else covered pass, so drawn after the
  // scene the gradient is shaded once per visible sky pixel instead of once per screen pixel.
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
}

}  // namespace engine
