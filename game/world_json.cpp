#include "game/world_json.h"

#include <nlohmann/json.hpp>

namespace walker {

const char* PropKindName(PropKind kind) {
  switch (kind) {
    case PropKind::kCrate:
      return "crate";
    case PropKind::kPillar:
    case PropKind::kPillarCap:
      return "pillar";
    case PropKind::kTrunk:
    case PropKind::kCrown:
      return "trunk";
    case PropKind::kRock:
      return "rock";
    case PropKind::kStep:
      return "step";
    case PropKind::kRamp:
      return "ramp";
  }
  return "prop";
}

const char* PropPartName(PropKind kind) {
  switch (kind) {
    case PropKind::kPillarCap:
      return "cap";
    case PropKind::kCrown:
      return "crown";
    case PropKind::kPillar:
      return "shaft";
    default:
      return PropKindName(kind);
  }
}

std::string WorldJson(const CollisionWorld& world, const std::vector<glm::vec3>& collectibles) {
  using nlohmann::json;
  auto vec = [](const glm::vec3& v) { return json::array({v.x, v.y, v.z}); };
  json colliders = json::array();
  for (const Collider& c : world.Colliders()) {
    json entry = {
        {"kind", PropKindName(c.kind)}, {"part", PropPartName(c.kind)}, {"center", vec(c.center)}};
    if (c.shape == ColliderShape::kSphere) {
      entry["shape"] = "sphere";
      entry["radius"] = c.radius;
    } else {
      entry["shape"] = "box";
      entry["size"] = vec(c.halfSize * 2.0f);
      entry["yaw_deg"] = c.yaw * (180.0f / 3.14159265358979f);
      entry["pitch_deg"] = c.pitch * (180.0f / 3.14159265358979f);
    }
    colliders.push_back(entry);
  }
  // The boundary is the inside of a square the hero's capsule never leaves.
  const float side = 2.0f * world.BoundaryHalfSize();
  colliders.push_back({{"kind", "boundary"},
                       {"part", "boundary"},
                       {"shape", "box"},
                       {"inside", true},
                       {"center", vec(glm::vec3(0.0f))},
                       {"size", vec(glm::vec3(side, 0.0f, side))},
                       {"yaw_deg", 0.0f},
                       {"pitch_deg", 0.0f}});
  json gems = json::array();
  for (const glm::vec3& gem : collectibles) gems.push_back({{"position", vec(gem)}});
  json document = {{"colliders", colliders},
                   {"collectibles", gems},
                   {"rotation",
                    "yaw_deg turns about +Y, as heading: 90 turns +Z toward +X; then pitch_deg "
                    "turns about the box's own X axis: a positive pitch lowers its +Z end"}};
  return document.dump(1);
}

}  // namespace walker
