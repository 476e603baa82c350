#pragma once
// CollisionWorld: the world's static colliders, and the hero's upright capsule moved among them.
//
// Colliders are built from the WorldLayout the world is drawn from: a box turned about +Y where a
// box is drawn (crates, pillars and their caps, trunks) and a sphere where a sphere is drawn
// (rocks, tree crowns), plus a square boundary the hero stays inside. The hero is a vertical
// capsule given by the point between its feet, a radius and a full height.
//
// Move() splits a motion into substeps of at most 10 cm, well under the thinnest collider's half
// width plus the capsule's radius, so no step, even 0.25 s at run speed, can carry the capsule's
// axis past a collider's middle and out of its far side. After
// each substep the capsule is pushed out horizontally (the hero stays on the ground), and the
// velocity loses its part into each contact, so the hero slides along walls and round corners.
// Layout: one flat vector of colliders with a bounding radius each for a cheap reject. No
// allocation after Build().

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "game/world_layout.h"

namespace walker {

enum class ColliderShape { kBox, kSphere };

struct Collider {
  PropKind kind = PropKind::kCrate;
  ColliderShape shape = ColliderShape::kBox;
  glm::vec3 center{0.0f};
  glm::vec3 halfSize{0.5f};  // boxes, in the box's own frame
  float yaw = 0.0f;          // boxes: radians about +Y
  float radius = 0.0f;       // spheres
  float reach = 0.0f;        // horizontal bounding radius about the centre, for the reject
};

struct Capsule {
  float radius = 0.3f;
  float height = 1.8f;  // from the feet to the top of the head
};

class CollisionWorld {
 public:
  // Colliders for every prop, and a boundary square of half side `boundaryHalfSize` around the
  // origin.
  void Build(const WorldLayout& layout, float boundaryHalfSize);

  // How deep the capsule standing at `feet` reaches into the deepest collider or past the
  // boundary, in metres; 0 when it touches nothing.
  float Penetration(const glm::vec3& feet, const Capsule& capsule) const;

  // Moves the capsule from `feet` by `motion` (its vertical part is ignored), sliding along what
  // it meets; returns where it ends. `velocity`, when given, loses its part into every contact.
  glm::vec3 Move(const glm::vec3& feet, const glm::vec3& motion, const Capsule& capsule,
                 glm::vec3* velocity) const;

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

// "crate", "pillar", "trunk", "rock" (the kinds of the world JSON); caps and crowns are parts of
// pillars and trees: PropPartName() tells them apart.
const char* PropKindName(PropKind kind);
const char* PropPartName(PropKind kind);

// The world JSON of `walker --world-json`: every collider and the boundary. Throws
// std::runtime_error naming the file when it cannot be written.
std::string WorldJson(const CollisionWorld& world);

}  // namespace walker
