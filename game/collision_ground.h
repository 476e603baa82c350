#pragma once
// CollisionGround: the collision world's ground query (CollisionWorld::GroundBelow) as the
// engine's GroundQuery, so foot IK stands on the same ground as the controller and the camera.

#include "engine/animation/ground_query.h"
#include "game/collision_world.h"

namespace walker {

class CollisionGround : public engine::GroundQuery {
 public:
  explicit CollisionGround(const CollisionWorld* world) : world_(world) {}
  engine::GroundSample Below(const glm::vec3& point, float maxDrop) const override {
    const GroundHit hit = world_->GroundBelow(point, maxDrop);
    return {hit.hit, hit.height, hit.normal};
  }

 private:
  const CollisionWorld* world_;
};

}  // namespace walker
