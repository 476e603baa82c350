#pragma once
// WorldLayout: where every prop of the demo's world stands, as plain data with no GL.
//
// Each placement is one drawn piece: its kind (what it is part of), its shape (a box turned about
// +Y and tilted about its own X axis, or a sphere), its centre, its full size (a sphere's size is
// its diameter on every axis), its yaw and pitch, and how it is painted. World draws the list and
// CollisionWorld turns the same list into colliders, so what the player sees and what blocks the
// player cannot drift apart. The layout comes from a seeded generator, so it is the same on every
// run.

#include <vector>

#include <glm/glm.hpp>

namespace walker {

// Half the side of the square the hero stays inside, centred on the start (metres).
constexpr float kWorldHalfSize = 60.0f;
// The ground to climb: kClimbSteps steps of 0.25 m by 0.4 m, 2 m wide, centred on x = kClimbX,
// rising toward +Z from z = kClimbStartZ to a landing 2 m deep, then a ramp down 5 m along +Z.
constexpr float kClimbX = -9.0f;
constexpr float kClimbStartZ = -2.0f;
constexpr int kClimbSteps = 5;

enum class PropKind { kCrate, kPillar, kPillarCap, kTrunk, kCrown, kRock, kStep, kRamp };
enum class PropShape { kBox, kSphere };
enum class PropSurface { kPlanks, kStone, kBark, kNone };

struct PropPlacement {
  PropKind kind = PropKind::kCrate;
  PropShape shape = PropShape::kBox;
  glm::vec3 center{0.0f};
  glm::vec3 size{1.0f};  // full extents of the box; the diameter of the sphere
  float yaw = 0.0f;      // radians about +Y
  float pitch = 0.0f;    // radians about the box's own X axis, after the yaw: a ramp's slope
  glm::vec3 color{1.0f};
  PropSurface surface = PropSurface::kNone;
  glm::vec2 uvTile{1.0f};
  float specular = 0.1f;
};

// A spot on the ground under a prop that gets a blob shadow.
struct ShadowSpot {
  glm::vec3 center;
  float radius;
};

struct WorldLayout {
  std::vector<PropPlacement> props;  // in drawing order
  std::vector<ShadowSpot> shadows;
  std::vector<glm::vec3> collectibles;  // each gem's centre, floating over what it sits on
};

WorldLayout MakeWorldLayout();

// The prop's model matrix for the unit box (size 1) or the unit sphere (radius 1).
glm::mat4 PropWorldMatrix(const PropPlacement& prop);

}  // namespace walker
