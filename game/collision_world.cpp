#include "game/collision_world.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

namespace walker {
namespace {

constexpr float kTiny = 1e-6f;

// The capsule's inner segment, from the centre of its lower sphere to that of its upper one.
struct Segment {
  float bottom, top;
};

Segment InnerSegment(const glm::vec3& feet, const Capsule& capsule) {
  const float bottom = feet.y + capsule.radius;
  return {bottom, std::max(bottom, feet.y + capsule.height - capsule.radius)};
}

// Turns a horizontal vector by `yaw` about +Y, the way glm::rotate does: (x, z) ->
// (x cos + z sin, -x sin + z cos). A negative yaw undoes it.
glm::vec2 Turn(const glm::vec2& v, float yaw) {
  const float c = std::cos(yaw), s = std::sin(yaw);
  return {c * v.x + s * v.y, -s * v.x + c * v.y};
}

}  // namespace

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

void CollisionWorld::Build(const WorldLayout& layout, float boundaryHalfSize) {
  colliders_.clear();
  colliders_.reserve(layout.props.size());
  for (const PropPlacement& prop : layout.props) {
    Collider collider;
    collider.kind = prop.kind;
    collider.center = prop.center;
    if (prop.shape == PropShape::kSphere) {
      collider.shape = ColliderShape::kSphere;
      collider.radius = prop.size.x * 0.5f;
      collider.reach = collider.radius;
    } else {
      collider.halfSize = prop.size * 0.5f;
      collider.yaw = prop.yaw;
      collider.reach = glm::length(glm::vec2(collider.halfSize.x, collider.halfSize.z));
    }
    colliders_.push_back(collider);
  }
  boundary_ = boundaryHalfSize;
}

glm::vec2 CollisionWorld::PushOut(const Collider& collider, const glm::vec3& feet,
                                  const Capsule& capsule) const {
  const Segment segment = InnerSegment(feet, capsule);
  const float r = capsule.radius;
  const glm::vec2 offset(feet.x - collider.center.x, feet.z - collider.center.z);
  if (collider.shape == ColliderShape::kSphere) {
    const float reach = r + collider.radius;
    const float nearestY = std::clamp(collider.center.y, segment.bottom, segment.top);
    const float vertical = std::fabs(collider.center.y - nearestY);
    if (vertical >= reach) return glm::vec2(0.0f);
    const float needed = std::sqrt(reach * reach - vertical * vertical);
    const float distance = glm::length(offset);
    if (distance >= needed) return glm::vec2(0.0f);
    const glm::vec2 away = distance > kTiny ? offset / distance : glm::vec2(1.0f, 0.0f);
    return away * (needed - distance);
  }
  // A box: work in its own frame, where it is axis-aligned and the capsule is still upright.
  const glm::vec3& half = collider.halfSize;
  const float vertical = std::max({0.0f, (collider.center.y - half.y) - segment.top,
                                   segment.bottom - (collider.center.y + half.y)});
  if (vertical >= r) return glm::vec2(0.0f);
  const float needed = std::sqrt(r * r - vertical * vertical);
  const glm::vec2 local = Turn(offset, -collider.yaw);
  const glm::vec2 nearest(std::clamp(local.x, -half.x, half.x),
                          std::clamp(local.y, -half.z, half.z));
  const glm::vec2 outside = local - nearest;
  const float distance = glm::length(outside);
  if (distance >= needed) return glm::vec2(0.0f);
  glm::vec2 push;
  if (distance > kTiny) {
    push = outside / distance * (needed - distance);
  } else {
    // The capsule's axis is inside the footprint: leave by the nearest face.
    const float exits[4] = {half.x - local.x, half.x + local.x, half.z - local.y, half.z + local.y};
    const glm::vec2 directions[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    const int best = static_cast<int>(std::min_element(exits, exits + 4) - exits);
    push = directions[best] * (exits[best] + needed);
  }
  return Turn(push, collider.yaw);
}

glm::vec3 CollisionWorld::Resolve(glm::vec3 feet, const Capsule& capsule,
                                  glm::vec3* velocity) const {
  constexpr int kRounds = 4;
  for (int round = 0; round < kRounds; ++round) {
    bool moved = false;
    for (const Collider& collider : colliders_) {
      const float reach = collider.reach + capsule.radius;
      const float dx = feet.x - collider.center.x, dz = feet.z - collider.center.z;
      if (dx * dx + dz * dz >= reach * reach) continue;
      const glm::vec2 push = PushOut(collider, feet, capsule);
      const float depth = glm::length(push);
      if (depth <= 0.0f) continue;
      feet.x += push.x;
      feet.z += push.y;
      moved = true;
      if (velocity) {
        const glm::vec2 normal = push / depth;
        const float into = velocity->x * normal.x + velocity->z * normal.y;
        if (into < 0.0f) {
          velocity->x -= normal.x * into;
          velocity->z -= normal.y * into;
        }
      }
    }
    const float limit = std::max(0.0f, boundary_ - capsule.radius);
    for (float* axis : {&feet.x, &feet.z}) {
      const float clamped = std::clamp(*axis, -limit, limit);
      if (clamped == *axis) continue;
      if (velocity) {
        float& v = axis == &feet.x ? velocity->x : velocity->z;
        if ((clamped - *axis) * v < 0.0f) v = 0.0f;
      }
      *axis = clamped;
    }
    if (!moved) break;
  }
  return feet;
}

float CollisionWorld::Penetration(const glm::vec3& feet, const Capsule& capsule) const {
  float deepest = 0.0f;
  for (const Collider& collider : colliders_) {
    deepest = std::max(deepest, glm::length(PushOut(collider, feet, capsule)));
  }
  const float limit = boundary_ - capsule.radius;
  deepest = std::max({deepest, std::fabs(feet.x) - limit, std::fabs(feet.z) - limit});
  return deepest;
}

glm::vec3 CollisionWorld::Move(const glm::vec3& feet, const glm::vec3& motion,
                               const Capsule& capsule, glm::vec3* velocity) const {
  const glm::vec2 flat(motion.x, motion.z);
  const float length = glm::length(flat);
  const int substeps = std::max(1, static_cast<int>(std::ceil(length / maxSubstep_)));
  const glm::vec2 step = flat / static_cast<float>(substeps);
  glm::vec3 position = feet;
  for (int i = 0; i < substeps; ++i) {
    position.x += step.x;
    position.z += step.y;
    position = Resolve(position, capsule, velocity);
  }
  return position;
}

glm::vec3 CollisionWorld::NearestFree(const glm::vec3& feet, const Capsule& capsule) const {
  constexpr float kFree = 1e-4f;
  if (Penetration(feet, capsule) <= kFree) return feet;
  glm::vec3 pushed = feet;
  for (int i = 0; i < 8; ++i) pushed = Resolve(pushed, capsule, nullptr);
  if (Penetration(pushed, capsule) <= kFree) return pushed;
  // Wedged between props: the nearest free point on rings around the spot.
  for (float ring = 0.1f; ring < 2.0f * boundary_; ring += 0.1f) {
    for (int k = 0; k < 32; ++k) {
      const float angle = k * (6.2831853f / 32.0f);
      const glm::vec3 candidate = feet + ring * glm::vec3(std::cos(angle), 0.0f, std::sin(angle));
      if (Penetration(candidate, capsule) <= kFree) return candidate;
    }
  }
  return feet;
}

std::string WorldJson(const CollisionWorld& world) {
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
                       {"yaw_deg", 0.0f}});
  json document = {{"colliders", colliders},
                   {"collectibles", json::array()},
                   {"rotation", "yaw_deg turns about +Y, as heading: 90 turns +Z toward +X"}};
  return document.dump(1);
}

}  // namespace walker
