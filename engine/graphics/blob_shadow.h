#pragma once
// BlobShadow: a soft dark disc on the ground (a level surface, y = 0 unless told) under a
// character, so it reads as standing on the ground. One unit quad drawn with alpha blending and a
// depth offset so it never fights the ground it lies on.

#include <glm/glm.hpp>

#include "engine/graphics/shader_program.h"

namespace engine {

class BlobShadow {
 public:
  BlobShadow();
  ~BlobShadow();
  BlobShadow(const BlobShadow&) = delete;
  BlobShadow& operator=(const BlobShadow&) = delete;

  // `center` is projected onto the level surface y = `groundHeight`; `radii` are the
  // half-extents along x and z in metres.
  void Draw(const glm::mat4& viewProjection, const glm::vec3& center, const glm::vec2& radii,
            float strength, float groundHeight = 0.0f);

 private:
  ShaderProgram program_;
  int viewProjection_, center_, radii_, strength_;
  unsigned vao_ = 0, buffer_ = 0;
};

}  // namespace engine
