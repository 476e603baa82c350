#pragma once
// DebugDraw: an overlay of coloured lines and points drawn on top of the scene (depth test off),
// used for the skeleton view and other teaching aids.
//
// Lines wider than a pixel are drawn as geometry: a core profile has no wide lines, so Flush()
// turns each segment into a screen-aligned quad of that many pixels, over a slightly wider dark
// quad that keeps it readable on any background (the skeleton over a striped shirt).
//
// Layout: one dynamic vertex buffer of (position, colour) pairs, sized at construction for
// `capacity` vertices, times six for the quads of wide lines. Lines and points are queued during a
// frame and drawn by Flush(); queuing and flushing never allocate, and anything past the capacity
// is dropped (and counted) rather than grown.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "engine/graphics/shader_program.h"

namespace engine {

class DebugDraw {
 public:
  explicit DebugDraw(size_t capacity = 16384);
  ~DebugDraw();
  DebugDraw(const DebugDraw&) = delete;
  DebugDraw& operator=(const DebugDraw&) = delete;

  void Line(const glm::vec3& a, const glm::vec3& b, const glm::vec4& color);
  void Point(const glm::vec3& p, const glm::vec4& color);
  // Queues a skeleton: a line from each bone to its parent and a point at each joint, all
  // transformed by `world`. Root bones get points only.
  void Skeleton(const glm::mat4* bonesAbsolute, const int32_t* parents, size_t count,
                const glm::mat4& world, const glm::vec4& boneColor, const glm::vec4& jointColor);
  // Draws and clears the queue. `viewProjection` maps world space to clip space; `lineWidth` is
  // in pixels (1: plain GL lines).
  void Flush(const glm::mat4& viewProjection, float pointSize = 6.0f, float lineWidth = 1.0f);
  size_t Dropped() const { return dropped_; }

 private:
  struct Vertex {
    glm::vec3 position;
    glm::vec4 color;
  };
  ShaderProgram program_;
  int worldViewProjection_, pointSize_;
  unsigned vao_ = 0, buffer_ = 0;
  size_t capacity_;
  std::vector<Vertex> lines_;
  std::vector<Vertex> points_;
  std::vector<Vertex> quads_;  // wide lines as triangles, in clip space
  size_t dropped_ = 0;
};

}  // namespace engine
