#include "engine/graphics/blob_shadow.h"

#include <glm/gtc/type_ptr.hpp>

#include "engine/graphics/gl.h"

namespace engine {

BlobShadow::BlobShadow() : program_("blob_shadow.vert", "blob_shadow.frag") {
  viewProjection_ = program_.Location("matVP");
  center_ = program_.Location("center");
  radii_ = program_.Location("radii");
  strength_ = program_.Location("strength");
  const float corners[8] = {-1, -1, 1, -1, 1, 1, -1, 1};
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &buffer_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  glBufferData(GL_ARRAY_BUFFER, sizeof(corners), corners, GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindVertexArray(0);
}

BlobShadow::~BlobShadow() {
  glDeleteBuffers(1, &buffer_);
  glDeleteVertexArrays(1, &vao_);
}

void BlobShadow::Draw(const glm::mat4& viewProjection, const glm::vec3& center,
                      const glm::vec2& radii, float strength, float groundHeight) {
  program_.Use();
  glUniformMatrix4fv(viewProjection_, 1, GL_FALSE, glm::value_ptr(viewProjection));
  const glm::vec3 onGround(center.x, groundHeight, center.z);
  glUniform3fv(center_, 1, glm::value_ptr(onGround));
  glUniform2fv(radii_, 1, glm::value_ptr(radii));
  glUniform1f(strength_, strength);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(-2.0f, -2.0f);
  glDisable(GL_CULL_FACE);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
  glBindVertexArray(0);
  glEnable(GL_CULL_FACE);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

}  // namespace engine
