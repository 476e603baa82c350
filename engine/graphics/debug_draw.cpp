#include "engine/graphics/debug_draw.h"

#include <algorithm>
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
  quads_.reserve(capacity * 6);
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  glGenBuffers(1, &buffer_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  glBufferData(GL_ARRAY_BUFFER, sizeof(Vertex) * capacity * 6, nullptr, GL_DYNAMIC_DRAW);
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

void DebugDraw::Flush(const glm::mat4& viewProjection, float pointSize, float lineWidth) {
  if (lines_.empty() && points_.empty()) return;
  const bool wide = lineWidth > 1.0f;
  if (wide) {
    // Each segment becomes two quads, offset across the segment's direction on the
    // screen by half the width in pixels: a dark edge, then the colour inside it.
    GLint viewport[4] = {0, 0, 1, 1};
    glGetIntegerv(GL_VIEWPORT, viewport);
    const glm::vec2 halfSize(0.5f * std::max(viewport[2], 1), 0.5f * std::max(viewport[3], 1));
    const float widths[2] = {lineWidth + 2.0f, lineWidth};
    for (int layer = 0; layer < 2; ++layer) {
      for (size_t i = 0; i + 1 < lines_.size(); i += 2) {
        const glm::vec4 a = viewProjection * glm::vec4(lines_[i].position, 1.0f);
        const glm::vec4 b = viewProjection * glm::vec4(lines_[i + 1].position, 1.0f);
        if (a.w <= 1e-6f || b.w <= 1e-6f) continue;  // behind the eye
        glm::vec2 along = (glm::vec2(b) / b.w - glm::vec2(a) / a.w) * halfSize;
        const float length = glm::length(along);
        along = length > 1e-6f ? along / length : glm::vec2(1.0f, 0.0f);
        const glm::vec2 across = glm::vec2(-along.y, along.x) * (0.5f * widths[layer]) / halfSize;
        const glm::vec4 color =
            layer == 0 ? glm::vec4(0.05f, 0.05f, 0.08f, lines_[i].color.a) : lines_[i].color;
        // Sent in normalised device coordinates (drawn with an identity matrix).
        const glm::vec3 na = glm::vec3(a) / a.w, nb = glm::vec3(b) / b.w;
        const glm::vec3 side(across, 0.0f);
        const glm::vec3 corners[6] = {na - side, na + side, nb + side,
                                      na - side, nb + side, nb - side};
        for (const glm::vec3& corner : corners) quads_.push_back({corner, color});
      }
    }
  }
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_PROGRAM_POINT_SIZE);
  program_.Use();
  glUniform1f(pointSize_, pointSize);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  // The quads' winding follows the segments' directions on the screen, so none may be culled.
  GLint culling = 0;
  glGetIntegerv(GL_CULL_FACE, &culling);
  glDisable(GL_CULL_FACE);
  if (wide && !quads_.empty()) {
    // Already in normalised device coordinates.
    const glm::mat4 identity(1.0f);
    glUniformMatrix4fv(worldViewProjection_, 1, GL_FALSE, glm::value_ptr(identity));
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof(Vertex) * quads_.size(), quads_.data());
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(quads_.size()));
  }
  glUniformMatrix4fv(worldViewProjection_, 1, GL_FALSE, glm::value_ptr(viewProjection));
  // Lines first, then points, so joints sit on top of their bones.
  if (!wide && !lines_.empty()) {
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof(Vertex) * lines_.size(), lines_.data());
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines_.size()));
  }
  if (!points_.empty()) {
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof(Vertex) * points_.size(), points_.data());
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(points_.size()));
  }
  glBindVertexArray(0);
  glEnable(GL_DEPTH_TEST);
  if (culling) glEnable(GL_CULL_FACE);
  lines_.clear();
  points_.clear();
  quads_.clear();
}

}  // namespace engine
