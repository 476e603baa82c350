#pragma once
// World JSON: the world's colliders and gems as `walker --world-json` writes them, for tools and
// checks outside the game. One entry per collider (its prop's kind and part, its shape, centre and
// size or radius, its turns in degrees), one for the boundary the hero never leaves, and the gems'
// positions; written from the CollisionWorld the game moves through, so the file matches play.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "game/collision_world.h"

namespace walker {

// "crate", "pillar", "trunk", "rock", "step", "ramp" (the kinds of the world JSON); caps and crowns
// are parts of pillars and trees: PropPartName() tells them apart.
const char* PropKindName(PropKind kind);
const char* PropPartName(PropKind kind);

// The world JSON of `walker --world-json`: every collider, the boundary, and the collectibles'
// positions.
std::string WorldJson(const CollisionWorld& world, const std::vector<glm::vec3>& collectibles);

}  // namespace walker
