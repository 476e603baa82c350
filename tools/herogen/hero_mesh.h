#pragma once
// HeroMesh: the character's skinned triangle mesh in the bind pose, in model space (metres).
//
// Flat vertex arrays (position, normal, uv, four joints and weights per vertex) and a triangle
// index list, counter-clockwise seen from outside. The body is built from swept tubes: each tube
// is a list of elliptical rings along a limb or the torso, closed at either end by a pole vertex,
// with UVs laid out by uv_layout.h and weights from skin_weights.h.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "skin_weights.h"

namespace herogen {

struct HeroMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> uvs;
  std::vector<VertexSkin> skins;
  std::vector<uint16_t> indices;
};

HeroMesh BuildHeroMesh();

}  // namespace herogen
