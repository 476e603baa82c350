#pragma once
// LineBatch: coloured world-space line segments collected during a frame and drawn in one call,
// for debug views such as the skeleton overlay.
//
// Layout: interleaved vertices (position xyz, colour rgba), two per segment, in a vertex buffer
// sized once for `capacity` segments. Add() beyond the capacity drops segments rather than
// allocating, so a frame never allocates.

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "engine/graphics/shader_program.h"

namespace engine {

class LineBatch {
 public:
  explicit LineBatch(size_t capacity);
  ~LineBatch();
  LineBatch(const LineBatch&) = delete;
  LineBatch& operator=(const LineBatch&) = delete;

  void Clear() { count_ = 0; }
  void Add(const glm::vec3& a, const glm::vec3& b, const glm::vec4& color);
  // Draws the collected segments, on top of everything when `overlay` is set.
  void Draw(const glm::mat4& viewProjection, bool overlay);
  size_t SegmentCount() const { return count_ / 2; }

 private:
  struct Vertex {
    glm::vec3 position;
    glm::vec4 color;
  };
  ShaderProgram program_;
  int viewProjection_;
  unsigned vao_ = 0, buffer_ = 0;
  std::vector<Vertex> vertices_;
  size_t count_ = 0;
};

}  // namespace engine
