#include "engine/animation/cpu_skinning.h"

#include <cmath>

namespace engine {

glm::mat4 SkinMatrix(const SkinnedVertex& vertex, const glm::mat4* palette, size_t paletteCount) {
  const float weights[4] = {vertex.weights.x, vertex.weights.y, vertex.weights.z,
                            1.0f - vertex.weights.x - vertex.weights.y - vertex.weights.z};
  glm::mat4 skin(0.0f);
  for (int k = 0; k < 4; ++k) {
    const uint16_t joint = vertex.joints[k];
    if (joint < paletteCount && weights[k] != 0.0f) skin += palette[joint] * weights[k];
  }
  return skin;
}

void SkinVertices(const SkinnedVertex* vertices, size_t count, const glm::mat4* palette,
                  size_t paletteCount, glm::vec3* outPositions, glm::vec3* outNormals) {
  for (size_t v = 0; v < count; ++v) {
    const glm::mat4 skin = SkinMatrix(vertices[v], palette, paletteCount);
    outPositions[v] = glm::vec3(skin * glm::vec4(vertices[v].position, 1.0f));
    if (outNormals) {
      const glm::vec3 n = glm::mat3(skin) * vertices[v].normal;
      const float length = std::sqrt(glm::dot(n, n));
      outNormals[v] = length > 0.0f ? n / length : vertices[v].normal;
    }
  }
}

}  // namespace engine
