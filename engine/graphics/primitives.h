#pragma once
// Primitives: small generated meshes (box, ground plane, sphere) in the engine's vertex format,
// for grounds, props and tests. Every vertex is bound to bone 0 at weight 1.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "engine/content/model_data.h"

namespace engine {

struct MeshGeometry {
  std::vector<SkinnedVertex> vertices;
  std::vector<uint32_t> indices;
};

// An axis-aligned box centred on `center`; UVs span 0..1 on each face.
MeshGeometry MakeBox(const glm::vec3& center, const glm::vec3& size);
// A square in the y = 0 plane facing +y, `size` metres across, split into `divisions` quads per
// side (finer grids light better per vertex); UVs span 0..size (one unit per metre).
MeshGeometry MakeGroundPlane(float size, int divisions);
// A UV sphere.
MeshGeometry MakeSphere(const glm::vec3& center, float radius, int slices, int stacks);

}  // namespace engine
