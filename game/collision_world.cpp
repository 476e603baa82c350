#include "game/collision_world.h"

#include <algorithm>
#include <cmath>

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

}  // namespace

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
      const glm::vec3 half = prop.size * 0.5f;
      const float cp = std::cos(prop.pitch), sp = std::fabs(std::sin(prop.pitch));
      collider.halfSize = half;
      collider.yaw = prop.yaw;
      collider.pitch = prop.pitch;
      collider.footprint = glm::vec3(half.x, half.y * cp + half.z * sp, half.z * cp + half.y * sp);
      collider.reach = glm::length(glm::vec2(collider.footprint.x, collider.footprint.z));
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
  // A box: work in its yawed frame, where it is axis-aligned (a tilted box by the upright box
  // that holds it) and the capsule is still upright.
  const glm::vec3& half = collider.footprint;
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
      if (capsule.stepHeight > 0.0f) {
        // Low enough to step onto: the ground query lifts the capsule onto it instead.
        const Rest rest = RestOn(collider, glm::vec2(feet.x, feet.z), capsule.radius);
        if (rest.hit && rest.stepTop <= feet.y + capsule.stepHeight) continue;
      }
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
  const Segment segment = InnerSegment(feet, capsule);
  const float r = capsule.radius;
  float deepest = 0.0f;
  for (const Collider& collider : colliders_) {
    const glm::vec2 offset(feet.x - collider.center.x, feet.z - collider.center.z);
    const float reach = collider.reach + r;
    if (glm::dot(offset, offset) >= reach * reach) continue;
    if (collider.shape == ColliderShape::kSphere) {
      const float nearestY = std::clamp(collider.center.y, segment.bottom, segment.top);
      const float distance =
          glm::length(glm::vec3(offset.x, nearestY - collider.center.y, offset.y));
      deepest = std::max(deepest, r + collider.radius - distance);
      continue;
    }
    // The nearest point of the capsule's axis to the box, in the box's yawed frame; the distance
    // along the axis is convex, and for an untilted box it is least level with the centre.
    const glm::vec2 local = Turn(offset, -collider.yaw);
    const auto closeness = [&](float y) {
      return -BoxDistance(collider, glm::vec3(local.x, y - collider.center.y, local.y));
    };
    const float y = collider.pitch == 0.0f
                        ? std::clamp(collider.center.y, segment.bottom, segment.top)
                        : GoldenMax(segment.bottom, segment.top, closeness);
    deepest = std::max(deepest, r + closeness(y));
  }
  const float limit = boundary_ - capsule.radius;
  deepest = std::max({deepest, std::fabs(feet.x) - limit, std::fabs(feet.z) - limit});
  return deepest;
}

GroundHit CollisionWorld::GroundBelow(const glm::vec3& point, float maxDrop, float radius) const {
  // A surface this little above the point still counts: a capsule resting on it stands there.
  constexpr float kAbove = 1e-4f;
  GroundHit best;
  if (point.y + kAbove >= 0.0f && point.y - maxDrop <= 0.0f) best.hit = true;  // the ground plane
  const glm::vec2 axis(point.x, point.z);
  for (const Collider& collider : colliders_) {
    const glm::vec2 offset = axis - glm::vec2(collider.center.x, collider.center.z);
    const float reach = collider.reach + radius;
    if (glm::dot(offset, offset) > reach * reach) continue;
    const Rest rest = RestOn(collider, axis, radius);
    // The surface touched must be at or below the point, and the feet resting on it in the drop.
    if (!rest.hit || rest.contact > point.y + kAbove || rest.feet > point.y + kAbove ||
        rest.feet < point.y - maxDrop) {
      continue;
    }
    if (best.hit && rest.feet <= best.height) continue;
    best.hit = true;
    best.height = rest.feet;
    best.normal = rest.normal;
  }
  return best;
}

glm::vec3 CollisionWorld::Move(const glm::vec3& feet, const glm::vec3& motion,
                               const Capsule& capsule, glm::vec3* velocity, bool* grounded) const {
  bool onGround = grounded ? *grounded : true;
  const bool rising = motion.y > 0.0f;
  const int substeps = std::max(1, static_cast<int>(std::ceil(glm::length(motion) / maxSubstep_)));
  const glm::vec3 step = motion / static_cast<float>(substeps);
  const float climb = capsule.stepHeight;
  glm::vec3 position = feet;
  for (int i = 0; i < substeps; ++i) {
    position = Resolve(position + step, capsule, velocity);
    // On the ground, follow it down a ledge; in the air, land on what the feet reach. Either way
    // climb what is at most a step above the feet.
    const float follow = onGround && !rising ? climb : 0.0f;
    const GroundHit ground =
        GroundBelow(position + glm::vec3(0.0f, climb, 0.0f), climb + follow, capsule.radius);
    if (!ground.hit) {
      onGround = false;
      continue;
    }
    if (rising) {
      // A jump that brushes a ledge's top goes on over it.
      position.y = std::max(position.y, ground.height);
      onGround = false;
      continue;
    }
    position.y = ground.height;
    onGround = true;
    if (velocity && velocity->y < 0.0f) velocity->y = 0.0f;
  }
  if (grounded) *grounded = onGround;
  return position;
}

float CollisionWorld::SphereCast(const glm::vec3& origin, const glm::vec3& direction,
                                 float maxDistance, float radius) const {
  // The colliders whose bounding sphere comes within `radius` of the path; past kMaxNear of them
  // every collider is traced.
  constexpr int kMaxNear = 64;
  int near[kMaxNear];
  int nearCount = 0;
  bool all = false;
  for (size_t i = 0; i < colliders_.size() && !all; ++i) {
    const Collider& c = colliders_[i];
    const float bound =
        (c.shape == ColliderShape::kSphere ? c.radius : glm::length(c.footprint)) + radius;
    const glm::vec3 toCentre = c.center - origin;
    const float along = std::clamp(glm::dot(toCentre, direction), 0.0f, maxDistance);
    const glm::vec3 gap = toCentre - direction * along;
    if (glm::dot(gap, gap) > bound * bound) continue;
    if (nearCount == kMaxNear) {
      all = true;
    } else {
      near[nearCount++] = static_cast<int>(i);
    }
  }
  const auto distanceTo = [&](const Collider& c, const glm::vec3& p) {
    if (c.shape == ColliderShape::kSphere) return glm::length(p - c.center) - c.radius;
    const glm::vec2 local = Turn(glm::vec2(p.x - c.center.x, p.z - c.center.z), -c.yaw);
    return BoxDistance(c, glm::vec3(local.x, p.y - c.center.y, local.y));
  };
  constexpr float kTouch = 1e-3f;
  constexpr int kMaxIterations = 64;
  float t = 0.0f;
  for (int iteration = 0; iteration < kMaxIterations && t < maxDistance; ++iteration) {
    const glm::vec3 p = origin + direction * t;
    float nearest = p.y;  // the ground plane
    if (all) {
      for (const Collider& c : colliders_) nearest = std::min(nearest, distanceTo(c, p));
    } else {
      for (int k = 0; k < nearCount; ++k) {
        nearest = std::min(nearest, distanceTo(colliders_[near[k]], p));
      }
    }
    const float free = nearest - radius;
    if (free < kTouch) return t;
    t += free;
  }
  return std::min(t, maxDistance);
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

}  // namespace walker
