// The follow camera against the world: CollisionWorld::SphereCast's distances, and the eye pulled
// in front of a pillar or the steps at once, then easing back out when the way is clear. These
// need no GL context; they live with the game's tests.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "game/collision_world.h"
#include "game/follow_camera.h"
#include "game/world_layout.h"

namespace {

using walker::CollisionWorld;
using walker::FollowCamera;
using walker::PropPlacement;

PropPlacement Box(glm::vec3 center, glm::vec3 size) {
  PropPlacement prop;
  prop.center = center;
  prop.size = size;
  return prop;
}

CollisionWorld WorldOf(std::initializer_list<PropPlacement> props) {
  walker::WorldLayout layout;
  layout.props = props;
  CollisionWorld world;
  world.Build(layout, 50.0f);
  return world;
}

// How far `p` is from the untilted, unturned boxes of `props` and from the ground plane: the
// test's own measure, not the world's.
float Clearance(std::initializer_list<PropPlacement> props, const glm::vec3& p) {
  float nearest = p.y;
  for (const PropPlacement& box : props) {
    const glm::vec3 q = glm::abs(p - box.center) - box.size * 0.5f;
    const float outside = glm::length(glm::max(q, glm::vec3(0.0f)));
    nearest = std::min(nearest, outside + std::min(std::max({q.x, q.y, q.z}), 0.0f));
  }
  return nearest;
}

TEST(GameCameraCast, StopsAtTheFirstColliderOrTheGround) {
  const CollisionWorld world = WorldOf({Box({0, 1, 5}, {2, 2, 1})});
  // Along +Z at 1 m high, the box's near face is at z = 4.5: a 0.2 m sphere stops 0.2 short.
  EXPECT_NEAR(world.SphereCast({0, 1, 0}, {0, 0, 1}, 10.0f, 0.2f), 4.3f, 2e-3f);
  // Passing beside the box, or over it, it runs its full length.
  EXPECT_EQ(world.SphereCast({1.5f, 1, 0}, {0, 0, 1}, 10.0f, 0.2f), 10.0f);
  EXPECT_EQ(world.SphereCast({0, 2.5f, 0}, {0, 0, 1}, 10.0f, 0.2f), 10.0f);
  // Down onto the ground plane from 2 m.
  EXPECT_NEAR(world.SphereCast({-3, 2, 0}, {0, -1, 0}, 10.0f, 0.2f), 1.8f, 2e-3f);
  // Starting inside: no way out.
  EXPECT_EQ(world.SphereCast({0, 1, 5}, {0, 0, 1}, 10.0f, 0.2f), 0.0f);
}

TEST(GameCameraCast, APillarBehindTheHeroPullsTheEyeInAndItEasesBackOut) {
  // The hero at the origin faces +Z; the camera trails 5 m behind, and a pillar stands 2 m back.
  const auto props = {Box({0, 1.5f, -2}, {0.6f, 3, 0.6f})};
  const CollisionWorld world = WorldOf(props);
  const CollisionWorld open = WorldOf({});
  FollowCamera camera;
  camera.SetCollision(&world);
  camera.Snap(glm::vec3(0.0f));
  const float full = camera.distance;
  float nearest = 1e9f;
  for (int i = 0; i < 60; ++i) {
    camera.Update(glm::vec3(0.0f), 1.0f / 60.0f);
    nearest = std::min(nearest, Clearance(props, camera.Eye()));
  }
  const float pulledIn = glm::length(camera.Eye() - camera.LookAt());
  EXPECT_LT(pulledIn, 2.0f - 0.3f);  // in front of the pillar's near face, at z > -1.7
  EXPECT_GT(pulledIn, 1.0f);
  EXPECT_GE(nearest, camera.eyeRadius - 2e-3f);  // never inside, not even for a frame
  // The pillar gone (the world without it): the eye moves back out smoothly, not at once.
  camera.SetCollision(&open);
  camera.Update(glm::vec3(0.0f), 1.0f / 60.0f);
  const float afterOneStep = glm::length(camera.Eye() - camera.LookAt());
  EXPECT_GT(afterOneStep, pulledIn);
  EXPECT_LT(afterOneStep, pulledIn + 0.5f * (full - pulledIn));
  for (int i = 0; i < 120; ++i) camera.Update(glm::vec3(0.0f), 1.0f / 60.0f);
  EXPECT_NEAR(glm::length(camera.Eye() - camera.LookAt()), full, 1e-2f);
}

TEST(GameCameraCast, TheEyeStaysOutOfTheStepsWhenLookingUpPastThem) {
  // The hero at the foot of five steps up to a 1.25 m landing, facing away from them (-Z), so the
  // camera trails over the steps; the orbit looks up from below as far as it may, so the unguarded
  // eye would sink into the landing.
  std::vector<PropPlacement> steps;
  for (int k = 0; k < 5; ++k) {
    const float height = 0.25f * (k + 1);
    steps.push_back(Box({0, height * 0.5f, -3.0f + 0.4f * (k + 0.5f)}, {2, height, 0.4f}));
  }
  steps.push_back(Box({0, 0.625f, 0}, {2, 1.25f, 2}));
  walker::WorldLayout layout;
  layout.props = steps;
  CollisionWorld world;
  world.Build(layout, 50.0f);
  FollowCamera camera;
  camera.yaw = 3.14159265f;
  camera.pitch = camera.minPitch;
  const glm::vec3 hero(0, 0, -4.0f);
  FollowCamera unguarded = camera;
  unguarded.Snap(hero);
  camera.SetCollision(&world);
  camera.Snap(hero);
  const auto clearance = [&](const glm::vec3& p) {
    float nearest = p.y;
    for (const PropPlacement& box : steps) {
      const glm::vec3 q = glm::abs(p - box.center) - box.size * 0.5f;
      nearest = std::min(nearest, glm::length(glm::max(q, glm::vec3(0.0f))) +
                                      std::min(std::max({q.x, q.y, q.z}), 0.0f));
    }
    return nearest;
  };
  EXPECT_LT(clearance(unguarded.Eye()), 0.0f);  // the case is real: it would be inside
  for (int i = 0; i < 60; ++i) {
    camera.Update(hero, 1.0f / 60.0f);
    EXPECT_GE(clearance(camera.Eye()), camera.eyeRadius - 2e-3f) << i;
  }
}

}  // namespace
