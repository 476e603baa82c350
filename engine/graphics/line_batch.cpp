#include "engine/graphics/line_batch.h"

#include <cstddef>

#include <glm/gtc/type_ptr.hpp>

#include "engine/graphics/gl.h"

namespace engine {

LineBatch::LineBatch(size_t capacity)
    : program_("debug_lines.vert", "debug_lines.frag"), vertices_(capacity * 2) {
  viewProjection_ = program_.Location("matVP");
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &buffer_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices_.size() * sizeof(Vertex)), nullptr,
               GL_DYNAMIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<void*>(offsetof(Vertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<void*>(offsetof(Vertex, color)));
  glBindVertexArray(0);
}

LineBatch::~LineBatch() {
  glDeleteBuffers(1, &buffer_);
  glDeleteVertexArrays(1, &vao_);
}

void LineBatch::Add(const glm::vec3& a, const glm::vec3& b, const glm::vec4& color) {
  if (count_ + 2 > vertices_.size()) return;
  vertices_[count_++] = {a, color};
  vertices_[count_++] = {b, color};
}

void LineBatch::Draw(const glm::mat4& viewProjection, bool overlay) {
  if (count_ == 0) return;
  program_.Use();
  glUniformMatrix4fv(viewProjection_, 1, GL_FALSE, glm::value_ptr(viewProjection));
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(count_ * sizeof(Vertex)),
                  vertices_.data());
  if (overlay) glDisable(GL_DEPTH_TEST);
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(count_));
  if (overlay) glEnable(GL_DEPTH_TEST);
  glBindVertexArray(0);
}

}  // namespace engine
