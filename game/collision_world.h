#pragma once
// CollisionWorld: the world's static colliders, and the hero's upright capsule moved among them.
//
// Colliders are built from the WorldLayout the world is drawn from: a box turned about +Y (and,
// for a ramp, tilted about its own X axis) where a box is drawn (crates, pillars and their caps,
// trunks, steps, ramps) and a sphere where a sphere is drawn (rocks, tree crowns), plus the ground
// plane y = 0 and a square boundary the hero stays inside. The hero is a vertical capsule given by
// the point between its feet, a radius and a full height.
//
// GroundBelow() is the one ground query: the highest surface under a point (or under a disc, for
// the capsule's rounded bottom) within a drop. Move() splits a motion into substeps of at most
// 10 cm, well under the thinnest collider's half width plus the capsule's radius, so no step, even
// 0.25 s at run speed, can carry the capsule's axis past a collider's middle and out of its far
// side. After each substep the capsule is pushed out horizontally from what stands higher than
// its step height, and then set on the ground below: surfaces up to the step height are climbed,
// and a grounded capsule follows the ground down as far. The velocity loses its part into each
// contact, so the hero slides along walls and round corners.
// Layout: one flat vector of colliders with a bounding radius each for a cheap reject. No
// allocation after Build().

#include <vector>

#include <glm/glm.hpp>

#include "game/collider_geometry.h"
#include "game/world_layout.h"

namespace walker {

struct Capsule {
  float radius = 0.3f;
  float height = 1.8f;      // from the feet to the top of the head
  float stepHeight = 0.3f;  // ledges up to this high are climbed, and followed down when grounded
};

struct GroundHit {
  bool hit = false;
  float height = 0.0f;        // world y of the surface
  glm::vec3 normal{0, 1, 0};  // unit surface normal
};

class CollisionWorld {
 public:
  // Colliders for every prop, and a boundary square of half side `boundaryHalfSize` around the
  // origin.
  void Build(const WorldLayout& layout, float boundaryHalfSize);

  // The highest surface under (point.x, point.z) at or below point.y, searched down to
  // point.y - maxDrop; hit=false when none. With a `radius`, the surface is felt through a disc:
  // `height` is where the feet of a capsule of that radius rest on it, its rounded bottom touching
  // the surface at `normal`.
  GroundHit GroundBelow(const glm::vec3& point, float maxDrop, float radius = 0.0f) const;

  // How deep the capsule standing at `feet` reaches into the deepest collider or past the
  // boundary, in metres; 0 when it touches nothing.
  float Penetration(const glm::vec3& feet, const Capsule& capsule) const;

  // Moves the capsule from `feet` by `motion`, sliding along what it meets, climbing ledges up to
  // its step height and landing on the ground; returns where it ends. `velocity`, when given,
  // loses its part into every contact, and its downward part on landing. `grounded`: on the way
  // in, whether the capsule starts on the ground (it then follows the ground down ledges up to its
  // step height); on the way out, whether it ends on the ground. Null: it starts on the ground.
  glm::vec3 Move(const glm::vec3& feet, const glm::vec3& motion, const Capsule& capsule,
                 glm::vec3* velocity, bool* grounded = nullptr) const;

  // How far a sphere of `radius` moves from `origin` along the unit `direction` before it touches
  // a collider or the ground plane, up to `maxDistance`; 0 when it starts touching. The camera's
  // cast: sphere tracing on the colliders' exact distances, after a reject of those away from the
  // path, so a miss costs little.
  float SphereCast(const glm::vec3& origin, const glm::vec3& direction, float maxDistance,
                   float radius) const;

  // The free position nearest `feet`: `feet` itself when it is free.
  glm::vec3 NearestFree(const glm::vec3& feet, const Capsule& capsule) const;

  const std::vector<Collider>& Colliders() const { return colliders_; }
  float BoundaryHalfSize() const { return boundary_; }

 private:
  // The horizontal push that takes the capsule out of one collider (zero when apart); its length
  // is how deep the capsule was, measured horizontally.
  glm::vec2 PushOut(const Collider& collider, const glm::vec3& feet, const Capsule& capsule) const;
  // Pushes out of every collider and the boundary, a few rounds; returns the corrected feet.
  glm::vec3 Resolve(glm::vec3 feet, const Capsule& capsule, glm::vec3* velocity) const;

  std::vector<Collider> colliders_;
  float boundary_ = 1e9f;
  float maxSubstep_ = 0.1f;
};

}  // namespace walker
