#pragma once
// Collider geometry: one collider (a box that may be turned about +Y and tilted about its own X
// axis, or a sphere) and the questions the collision world asks of one at a time: where a vertical
// line meets a box, a point's signed distance to a box, and where a capsule standing over a point
// rests on a collider. CollisionWorld (collision_world.h) runs them over its colliders.
//
// Layout: Collider is plain data, its box in its own frame (centre, half size, yaw, pitch) plus
// the bounds the world's quick rejects use (footprint, reach).

#include <glm/glm.hpp>

#include "game/world_layout.h"

namespace walker {

enum class ColliderShape { kBox, kSphere };

struct Collider {
  PropKind kind = PropKind::kCrate;
  ColliderShape shape = ColliderShape::kBox;
  glm::vec3 center{0.0f};
  glm::vec3 halfSize{0.5f};   // boxes, in the box's own frame
  float yaw = 0.0f;           // boxes: radians about +Y
  float pitch = 0.0f;         // boxes: radians about the box's own X axis, after the yaw (ramps)
  glm::vec3 footprint{0.5f};  // boxes: half extents in the yawed frame, enclosing any pitch
  float radius = 0.0f;        // spheres
  float reach = 0.0f;         // horizontal bounding radius about the centre, for the reject
};

// Turns a horizontal vector by `yaw` about +Y, the way glm::rotate does: (x, z) ->
// (x cos + z sin, -x sin + z cos). A negative yaw undoes it.
glm::vec2 Turn(const glm::vec2& v, float yaw);

// Where the vertical line at (x, z) of a box's yawed frame (relative to its centre) meets the box:
// from lo to hi (relative to the centre), with the outward normal of the face at hi, in the yawed
// frame. The box is tilted by its pitch about its own X axis, so its own y and z of a point
// (x, Y, z) are Y cos + z sin and z cos - Y sin.
struct Span {
  bool hit = false;
  float lo = -1e30f, hi = 1e30f;
  glm::vec3 topNormal{0.0f, 1.0f, 0.0f};
};

Span VerticalSpan(const Collider& box, float x, float z);

// The signed distance from a point of the box's yawed frame (relative to its centre) to the box.
float BoxDistance(const Collider& box, const glm::vec3& p);

// The maximum of a concave function (the minimum of a convex one: pass its negation) on [a, b],
// by golden-section search; returns the argument.
template <typename F>
float GoldenMax(float a, float b, const F& f) {
  constexpr float kRatio = 0.618034f;
  float x1 = b - kRatio * (b - a), x2 = a + kRatio * (b - a);
  float f1 = f(x1), f2 = f(x2);
  for (int i = 0; i < 24; ++i) {
    if (f1 < f2) {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + kRatio * (b - a);
      f2 = f(x2);
    } else {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - kRatio * (b - a);
      f1 = f(x1);
    }
  }
  return 0.5f * (a + b);
}

// Where a capsule of `radius` standing over `axis` (world x, z) rests on one collider: its feet's
// height, the height of the point it touches, and the normal there. A ledge is a step by the
// height of that point; a sphere is one by its top.
struct Rest {
  bool hit = false;
  float feet = 0.0f;
  float contact = 0.0f;
  float stepTop = 0.0f;
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
};

Rest RestOn(const Collider& collider, const glm::vec2& axis, float radius);

}  // namespace walker
