#pragma once
// FollowCamera: a third-person camera that orbits and trails the character.
//
// It is described by yaw (radians; it looks along (sin yaw, 0, cos yaw)), pitch (radians, positive
// looks down), distance and a look-at height above the character. The eye and the look-at point
// chase their goals exponentially (frame-rate independent smoothing). Pitch and distance are
// clamped, and the eye is kept above the ground plane whatever the orbit asks for. With a
// CollisionWorld, a sphere of eyeRadius cast from the look-at point toward the eye pulls the eye
// in front of any prop or ground in the way, at once; when the way clears, the eye's chase of its
// goal eases it back out.

#include <glm/glm.hpp>

#include "engine/graphics/camera.h"
#include "game/collision_world.h"

namespace walker {

class FollowCamera {
 public:
  float yaw = 0.0f;
  float pitch = 0.3f;
  float distance = 5.0f;
  float lookHeight = 1.2f;
  float minDistance = 1.5f, maxDistance = 14.0f;
  float minPitch = -0.35f, maxPitch = 1.35f;
  float minEyeHeight = 0.25f;  // metres above the ground
  float smoothing = 8.0f;      // 1/s
  float eyeRadius = 0.2f;      // metres kept clear round the eye, beyond the near plane's corners

  // The eye keeps out of `world`'s colliders (null: only the ground plane's height limit); the
  // world must outlive the camera.
  void SetCollision(const CollisionWorld* world) { world_ = world; }
  void Orbit(float yawDelta, float pitchDelta);
  void Zoom(float steps);  // positive steps move closer
  // Jumps straight to the goal (first frame, teleports).
  void Snap(const glm::vec3& subject);
  void Update(const glm::vec3& subject, float dt);
  void Apply(engine::Camera& camera) const;

  const glm::vec3& Eye() const { return eye_; }
  const glm::vec3& LookAt() const { return lookAt_; }

 private:
  glm::vec3 GoalEye(const glm::vec3& goalLookAt) const;
  void ClampEye();  // above the ground, and out of the colliders along the way from the look-at

  glm::vec3 eye_{0.0f, 2.0f, -5.0f};
  glm::vec3 lookAt_{0.0f, 1.0f, 0.0f};
  const CollisionWorld* world_ = nullptr;
};

}  // namespace walker
