#pragma once
// CPU skinning: the shader's vertex blend done on the CPU, for tools (the pose report) and for
// checking GPU output.
//
// Each vertex blends the palette matrices of its four joints; the fourth weight is taken as
// 1 - (w0 + w1 + w2), exactly as the skinning shader does, so both agree on files whose weights do
// not quite sum to one. Positions use the full blended matrix, normals its upper 3x3 followed by a
// normalisation. Joints outside the palette contribute nothing. Outputs are indexed like
// ModelData::vertices; nothing allocates.

#include <cstddef>

#include <glm/glm.hpp>

#include "engine/content/model_data.h"

namespace engine {

// The blended skinning matrix of one vertex.
glm::mat4 SkinMatrix(const SkinnedVertex& vertex, const glm::mat4* palette, size_t paletteCount);

// outPositions (and outNormals, unless null) hold `count` entries.
void SkinVertices(const SkinnedVertex* vertices, size_t count, const glm::mat4* palette,
                  size_t paletteCount, glm::vec3* outPositions, glm::vec3* outNormals);

}  // namespace engine
