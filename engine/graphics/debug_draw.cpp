#include "engine/graphics/debug_draw.h"

#include <cstddef>

#include <glm/gtc/type_ptr.hpp>

#include "engine/graphics/gl.h"

namespace engine {

DebugDraw::DebugDraw(size_t capacity)
    : program_("debug_lines.vert", "debug_lines.frag"),
      worldViewProjection_(program_.Location("matWVP")),
      pointSize_(program_.Location("pointSize")),
      capacity_(capacity) {
  lines_.reserve(capacity);
  points_.reserve(capacity);
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  glGenBuffers(1, &buffer_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  glBufferData(GL_ARRAY_BUFFER, sizeof(Vertex) * capacity, nullptr, GL_DYNAMIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<const void*>(offsetof(Vertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<const void*>(offsetof(Vertex, color)));
  glBindVertexArray(0);
}

DebugDraw::~DebugDraw() {
  if (buffer_) glDeleteBuffers(1, &buffer_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
}

void DebugDraw::Line(const glm::vec3& a, const glm::vec3& b, const glm::vec4& color) {
  if (lines_.size() + 2 > capacity_) {
    ++dropped_;
    return;
  }
  lines_.push_back({a, color});
  lines_.push_back({b, color});
}

void DebugDraw::Point(const glm::vec3& p, const glm::vec4& color) {
  if (points_.size() + 1 > capacity_) {
    ++dropped_;
    return;
  }
  points_.push_back({p, color});
}

void DebugDraw::Skeleton(const glm::mat4* bonesAbsolute, const int32_t* parents, size_t count,
                         const glm::mat4& world, const glm::vec4& boneColor,
                         const glm::vec4& jointColor) {
  for (size_t i = 0; i < count; ++i) {
    const glm::vec3 joint = glm::vec3(world * bonesAbsolute[i][3]);
    Point(joint, jointColor);
    if (parents[i] >= 0 && static_cast<size_t>(parents[i]) < count) {
      Line(glm::vec3(world * bonesAbsolute[parents[i]][3]), joint, boneColor);
    }
  }
}

void DebugDraw::Flush(const glm::mat4& viewProjection, float pointSize) {
  if (lines_.empty() && points_.empty()) return;
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_PROGRAM_POINT_SIZE);
  program_.Use();
  glUniformMatrix4fv(worldViewProjection_, 1, GL_FALSE, glm::value_ptr(viewProjection));
  glUniform1f(pointSize_, pointSize);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  // Lines first, then points, so joints sit on top of their bones.
  if (!lines_.empty()) {
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof(Vertex) * lines_.size(), lines_.data());
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines_.size()));
  }
  if (!points_.empty()) {
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof(Vertex) * points_.size(), points_.data());
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(points_.size()));
  }
  glBindVertexArray(0);
  glEnable(GL_DEPTH_TEST);
  lines_.clear();
  points_.clear();
}

}  // namespace engine
