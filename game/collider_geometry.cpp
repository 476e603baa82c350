#include "game/collider_geometry.h"

#include <algorithm>
#include <cmath>

namespace walker {

// Turns a horizontal vector by `yaw` about +Y, the way glm::rotate does: (x, z) ->
// (x cos + z sin, -x sin + z cos). A negative yaw undoes it.
glm::vec2 Turn(const glm::vec2& v, float yaw) {
  const float c = std::cos(yaw), s = std::sin(yaw);
  return {c * v.x + s * v.y, -s * v.x + c * v.y};
}

Span VerticalSpan(const Collider& box, float x, float z) {
  Span span;
  const glm::vec3& half = box.halfSize;
  if (std::fabs(x) > half.x) return span;
  const float cp = std::cos(box.pitch), sp = std::sin(box.pitch);
  // Each of the box's own y and z is alpha + beta * Y, held within +-half.
  const struct {
    float alpha, beta, half;
    glm::vec3 axis;
  } slabs[2] = {{z * sp, cp, half.y, {0.0f, cp, sp}}, {z * cp, -sp, half.z, {0.0f, -sp, cp}}};
  for (const auto& slab : slabs) {
    if (std::fabs(slab.beta) < 1e-7f) {
      if (std::fabs(slab.alpha) > slab.half) return span;
      continue;
    }
    const float toPlus = (slab.half - slab.alpha) / slab.beta;
    const float toMinus = (-slab.half - slab.alpha) / slab.beta;
    const float upper = slab.beta > 0.0f ? toPlus : toMinus;
    const float lower = slab.beta > 0.0f ? toMinus : toPlus;
    if (upper < span.hi) {
      span.hi = upper;
      span.topNormal = slab.beta > 0.0f ? slab.axis : -slab.axis;
    }
    span.lo = std::max(span.lo, lower);
  }
  span.hit = span.lo <= span.hi;
  return span;
}

// The signed distance from a point of the box's yawed frame (relative to its centre) to the box.
float BoxDistance(const Collider& box, const glm::vec3& p) {
  const float cp = std::cos(box.pitch), sp = std::sin(box.pitch);
  const glm::vec3 own(p.x, p.y * cp + p.z * sp, p.z * cp - p.y * sp);
  const glm::vec3 q = glm::abs(own) - box.halfSize;
  return glm::length(glm::max(q, glm::vec3(0.0f))) + std::min(std::max({q.x, q.y, q.z}), 0.0f);
}

Rest RestOn(const Collider& collider, const glm::vec2& axis, float radius) {
  Rest rest;
  const glm::vec2 offset = axis - glm::vec2(collider.center.x, collider.center.z);
  if (collider.shape == ColliderShape::kSphere) {
    const float reach = collider.radius + radius;
    const float distance = glm::length(offset);
    if (reach <= 0.0f || distance > reach) return rest;
    const float centre = collider.center.y + std::sqrt(reach * reach - distance * distance);
    rest.hit = true;
    rest.feet = centre - radius;
    rest.contact = rest.feet + radius - radius * (centre - collider.center.y) / reach;
    rest.stepTop = collider.center.y + collider.radius;
    rest.normal = glm::normalize(glm::vec3(axis.x, centre, axis.y) - collider.center);
    return rest;
  }
  const glm::vec2 local = Turn(offset, -collider.yaw);
  const float outside = std::max(0.0f, std::fabs(local.x) - collider.halfSize.x);
  if (outside > radius) return rest;
  const float reach = std::sqrt(radius * radius - outside * outside);
  const float x = std::clamp(local.x, -collider.halfSize.x, collider.halfSize.x);
  const float z0 = std::max(local.y - reach, -collider.footprint.z);
  const float z1 = std::min(local.y + reach, collider.footprint.z);
  if (z0 > z1) return rest;
  // The height of the capsule's lower sphere's centre when it rests on the box's top at z.
  const auto centreOver = [&](float z) {
    const Span span = VerticalSpan(collider, x, z);
    if (!span.hit) return -1e30f;
    const float dz = z - local.y;
    return span.hi + std::sqrt(std::max(0.0f, reach * reach - dz * dz));
  };
  const float z =
      collider.pitch == 0.0f ? std::clamp(local.y, z0, z1) : GoldenMax(z0, z1, centreOver);
  const Span span = VerticalSpan(collider, x, z);
  if (!span.hit) return rest;
  const float centre = centreOver(z);
  const glm::vec3 away = glm::vec3(local.x, centre, local.y) - glm::vec3(x, span.hi, z);
  const float awayLength = glm::length(away);
  const glm::vec3 normal = awayLength > 1e-5f ? away / awayLength : span.topNormal;
  const glm::vec2 turned = Turn(glm::vec2(normal.x, normal.z), collider.yaw);
  rest.hit = true;
  rest.feet = collider.center.y + centre - radius;
  rest.contact = rest.stepTop = collider.center.y + span.hi;
  rest.normal = glm::vec3(turned.x, normal.y, turned.y);
  return rest;
}

}  // namespace walker
