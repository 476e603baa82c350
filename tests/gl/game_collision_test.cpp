// The hero's capsule against the world's colliders: push-out, sliding, corners, tunnelling at run
// speed with a 0.25 s step, spawning inside a prop, and one collider for every drawn prop. These
// need no GL context; they live with the game's tests.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "game/character_controller.h"
#include "game/collision_world.h"
#include "game/world_layout.h"

namespace {

using walker::Capsule;
using walker::CollisionWorld;
using walker::PropKind;
using walker::PropPlacement;
using walker::PropShape;
using walker::WorldLayout;

PropPlacement Box(glm::vec3 center, glm::vec3 size, float yaw = 0.0f, float pitch = 0.0f) {
  PropPlacement prop;
  prop.kind = PropKind::kCrate;
  prop.center = center;
  prop.size = size;
  prop.yaw = yaw;
  prop.pitch = pitch;
  return prop;
}

PropPlacement Ball(glm::vec3 center, float radius) {
  PropPlacement prop;
  prop.kind = PropKind::kRock;
  prop.shape = PropShape::kSphere;
  prop.center = center;
  prop.size = glm::vec3(2.0f * radius);
  return prop;
}

CollisionWorld WorldOf(std::initializer_list<PropPlacement> props, float boundary = 50.0f) {
  WorldLayout layout;
  layout.props = props;
  CollisionWorld world;
  world.Build(layout, boundary);
  return world;
}

// Moves like the game: `steps` steps of `dt` toward `velocity`. Each step starts from the intended
// velocity again, as the controller's steering does, and contacts take their part of it within
// the step. `path`, when given, receives every position.
glm::vec3 Walk(const CollisionWorld& world, glm::vec3 feet, glm::vec3 velocity, float dt, int steps,
               float* deepest = nullptr, std::vector<glm::vec3>* path = nullptr) {
  const Capsule capsule;
  if (path) path->push_back(feet);
  for (int i = 0; i < steps; ++i) {
    glm::vec3 stepVelocity = velocity;
    feet = world.Move(feet, stepVelocity * dt, capsule, &stepVelocity);
    if (deepest) *deepest = std::max(*deepest, world.Penetration(feet, capsule));
    if (path) path->push_back(feet);
  }
  return feet;
}

// Whether the straight line from `a` to `b` cuts the prop's footprint on the ground: the capsule's
// axis jumping across the prop between two steps.
bool CrossesFootprint(const walker::Collider& prop, glm::vec3 a, glm::vec3 b) {
  const glm::vec2 center(prop.center.x, prop.center.z);
  auto local = [&](glm::vec3 p) {  // into the box's frame: undo glm's turn of +Z toward +X
    const glm::vec2 d = glm::vec2(p.x, p.z) - center;
    const float c = std::cos(prop.yaw), s = std::sin(prop.yaw);
    return glm::vec2(c * d.x - s * d.y, s * d.x + c * d.y);
  };
  const glm::vec2 p = local(a), q = local(b);
  if (prop.shape == walker::ColliderShape::kSphere) {
    const glm::vec2 d = q - p;
    const float t =
        glm::dot(d, d) > 0 ? std::clamp(-glm::dot(p, d) / glm::dot(d, d), 0.0f, 1.0f) : 0;
    return glm::length(p + d * t) < prop.radius;
  }
  // Clip the segment against the rectangle, one slab per axis.
  float enter = 0, leave = 1;
  const float half[2] = {prop.halfSize.x, prop.halfSize.z};
  for (int axis = 0; axis < 2; ++axis) {
    const float start = p[axis], delta = q[axis] - p[axis];
    if (std::fabs(delta) < 1e-9f) {
      if (std::fabs(start) > half[axis]) return false;
      continue;
    }
    float t0 = (-half[axis] - start) / delta, t1 = (half[axis] - start) / delta;
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
    if (enter > leave) return false;
  }
  return true;
}

TEST(GameGround, TheFlatGroundIsFoundWithinTheDropOnly) {
  const CollisionWorld world = WorldOf({});
  const walker::GroundHit hit = world.GroundBelow({3, 1, -2}, 2.0f);
  EXPECT_TRUE(hit.hit);
  EXPECT_EQ(hit.height, 0.0f);
  EXPECT_EQ(hit.normal, glm::vec3(0, 1, 0));
  EXPECT_FALSE(world.GroundBelow({3, 5, -2}, 1.0f).hit);      // too far down
  EXPECT_FALSE(world.GroundBelow({3, -0.5f, -2}, 1.0f).hit);  // the ground is above the point
}

TEST(GameGround, ABoxTopIsTheHighestSurfaceAtOrBelowThePoint) {
  const CollisionWorld world = WorldOf({Box({0, 0.5f, 0}, {1, 1, 1}, 0.4f)});
  walker::GroundHit hit = world.GroundBelow({0.1f, 3, 0.1f}, 5.0f);
  EXPECT_TRUE(hit.hit);
  EXPECT_NEAR(hit.height, 1.0f, 1e-6f);
  EXPECT_NEAR(hit.normal.y, 1.0f, 1e-6f);
  // Below the box's top the box is no ground: the point sees the ground plane under it.
  hit = world.GroundBelow({0.1f, 0.8f, 0.1f}, 5.0f);
  EXPECT_TRUE(hit.hit);
  EXPECT_EQ(hit.height, 0.0f);
  // Just inside and just outside the yawed box's corner, turned the way glm turns +Z toward +X.
  const float c = std::cos(0.4f), s = std::sin(0.4f);
  const glm::vec3 corner(c * 0.5f + s * 0.5f, 3, -s * 0.5f + c * 0.5f);
  EXPECT_NEAR(world.GroundBelow(corner * glm::vec3(0.98f, 1, 0.98f), 5.0f).height, 1.0f, 1e-6f);
  EXPECT_EQ(world.GroundBelow(corner * glm::vec3(1.02f, 1, 1.02f), 5.0f).height, 0.0f);
  // Felt through a capsule's disc, 0.1 m past the box's +X face (no yaw): the rounded bottom rests
  // on the edge, lower than the top by r - sqrt(r^2 - 0.1^2).
  const CollisionWorld square = WorldOf({Box({0, 0.5f, 0}, {1, 1, 1})});
  hit = square.GroundBelow({0.6f, 3, 0}, 5.0f, 0.3f);
  EXPECT_NEAR(hit.height, 1.0f - 0.3f + std::sqrt(0.09f - 0.01f), 1e-5f);
  EXPECT_NEAR(hit.normal.x, 0.1f / 0.3f, 1e-4f);
  EXPECT_EQ(square.GroundBelow({0.81f, 3, 0}, 5.0f, 0.3f).height, 0.0f);
}

TEST(GameGround, ASphereAndARampGiveTheirSurfaceAndNormal) {
  const CollisionWorld rock = WorldOf({Ball({0, 0.2f, 0}, 0.3f)});
  walker::GroundHit hit = rock.GroundBelow({0.1f, 2, 0}, 3.0f);
  EXPECT_NEAR(hit.height, 0.2f + std::sqrt(0.09f - 0.01f), 1e-5f);
  EXPECT_NEAR(glm::length(hit.normal), 1.0f, 1e-5f);
  EXPECT_NEAR(hit.normal.x, 0.1f / 0.3f, 1e-4f);
  // A ramp: a 4 m slab tilted by 15 degrees, so its +Z end is lower. Its top face is the plane
  // through the top of its centre with the tilted normal (0, cos, sin).
  const float pitch = 15.0f * 3.14159265f / 180.0f;
  const CollisionWorld ramp = WorldOf({Box({0, 0.5f, 0}, {2, 0.4f, 4}, 0.0f, pitch)});
  const float topAtCentre = 0.5f + 0.2f / std::cos(pitch);
  for (float z : {-1.0f, 0.0f, 1.5f}) {
    hit = ramp.GroundBelow({0.3f, 3, z}, 5.0f);
    EXPECT_NEAR(hit.height, topAtCentre - z * std::tan(pitch), 1e-4f) << z;
    EXPECT_NEAR(hit.normal.y, std::cos(pitch), 1e-4f);
    EXPECT_NEAR(hit.normal.z, std::sin(pitch), 1e-4f);
  }
  // A capsule on the slope rests a little higher than the plane under its axis: its rounded
  // bottom touches uphill of it, r (1 / cos - 1) higher.
  hit = ramp.GroundBelow({0.3f, 3, 0}, 5.0f, 0.3f);
  EXPECT_NEAR(hit.height, topAtCentre + 0.3f * (1.0f / std::cos(pitch) - 1.0f), 1e-4f);
  EXPECT_NEAR(ramp.Penetration({0.3f, hit.height, 0}, Capsule{}), 0.0f, 1e-4f);
  EXPECT_GT(ramp.Penetration({0.3f, hit.height - 0.02f, 0}, Capsule{}), 0.01f);
}

TEST(GameCollision, PushesTheCapsuleOutOfABoxFaceAndAYawedBox) {
  const CollisionWorld world = WorldOf({Box({0, 0.5f, 0}, {1, 1, 1})});
  const Capsule capsule;
  // 0.2 m from the +X face: 0.1 m inside the capsule's radius.
  EXPECT_NEAR(world.Penetration({0.7f, 0, 0}, capsule), 0.1f, 1e-5f);
  const glm::vec3 out = world.NearestFree({0.7f, 0, 0}, capsule);
  EXPECT_NEAR(out.x, 0.8f, 1e-4f);
  EXPECT_NEAR(out.z, 0.0f, 1e-5f);
  // Far enough away, or above the box's top, nothing touches.
  EXPECT_EQ(world.Penetration({0.81f, 0, 0}, capsule), 0.0f);
  EXPECT_EQ(world.Penetration({0.0f, 1.31f, 0}, capsule), 0.0f);

  // A box turned by 45 degrees reaches 0.707 m along +X: its corner is there, not its face.
  const CollisionWorld turned = WorldOf({Box({0, 0.5f, 0}, {1, 1, 1}, 0.7853982f)});
  EXPECT_NEAR(turned.Penetration({0.9f, 0, 0}, capsule), 0.3f - (0.9f - 0.7071068f), 1e-4f);
  EXPECT_EQ(turned.Penetration({1.01f, 0, 0}, capsule), 0.0f);
}

TEST(GameCollision, SlidesAlongAWallInsteadOfStopping) {
  // A wall along X at z = 2; the hero walks at 45 degrees into it.
  const CollisionWorld world = WorldOf({Box({0, 1, 2.25f}, {20, 2, 0.5f})});
  const glm::vec3 diagonal = glm::vec3(1, 0, 1) * (1.4f / std::sqrt(2.0f));
  float deepest = 0;
  const glm::vec3 end = Walk(world, {0, 0, 0}, diagonal, 1.0f / 60.0f, 180, &deepest);
  EXPECT_NEAR(end.z, 2.0f - 0.3f, 1e-4f);  // against the wall
  EXPECT_GT(end.x, 2.5f);                  // and still going along it
  EXPECT_LE(deepest, 1e-4f);
}

TEST(GameCollision, NoStickingAtCorners) {
  // Past a box's outer corner: brushing it on the way leaves the hero moving on beyond it.
  const CollisionWorld box = WorldOf({Box({1, 0.5f, 0}, {1, 1, 1})});
  const glm::vec3 along(0, 0, 1.4f);
  const glm::vec3 passed = Walk(box, {0.35f, 0, -3}, along, 1.0f / 60.0f, 300);
  EXPECT_GT(passed.z, 2.0f);
  // Into an inner corner of two walls: it stops in the corner, touching both, inside neither.
  const CollisionWorld corner =
      WorldOf({Box({0, 1, 2.25f}, {6, 2, 0.5f}), Box({2.25f, 1, 0}, {0.5f, 2, 6})});
  float deepest = 0;
  const glm::vec3 end = Walk(corner, {0, 0, 0}, glm::vec3(1, 0, 1), 1.0f / 60.0f, 240, &deepest);
  EXPECT_NEAR(end.x, 1.7f, 1e-3f);
  EXPECT_NEAR(end.z, 1.7f, 1e-3f);
  EXPECT_LE(deepest, 1e-4f);
  // And it walks back out of the corner freely.
  const glm::vec3 back = Walk(corner, end, glm::vec3(-1.4f, 0, 0), 1.0f / 60.0f, 60);
  EXPECT_NEAR(back.x, end.x - 1.4f, 1e-3f);
}

TEST(GameCollision, NoTunnellingAtRunSpeedWithAQuarterSecondStep) {
  // Every ground-level prop of the real world, approached head-on (along each face normal of a
  // box, from 8 directions at a sphere) at run speed with 0.25 s steps, 0.875 m a step, wider
  // than a trunk: no step carries the hero across the prop, and none ends inside anything. (It may
  // slide round a prop when a neighbour or a low crown turns it aside.)
  const WorldLayout layout = walker::MakeWorldLayout();
  CollisionWorld world;
  world.Build(layout, walker::kWorldHalfSize);
  const Capsule capsule;
  int approaches = 0;
  for (const walker::Collider& prop : world.Colliders()) {
    if (prop.kind == PropKind::kCrown || prop.kind == PropKind::kPillarCap) continue;
    // Steps and the ramp are ground to climb; the climbing tests walk over them.
    if (prop.kind == PropKind::kStep || prop.kind == PropKind::kRamp) continue;
    const bool box = prop.shape == walker::ColliderShape::kBox;
    if (prop.center.y - (box ? prop.halfSize.y : prop.radius) > 1.0f) continue;  // stacked crates
    const int directions = box ? 4 : 8;
    for (int k = 0; k < directions; ++k) {
      const float angle = (box ? prop.yaw : 0.0f) + k * (6.2831853f / directions);
      // Toward the prop, turned the way glm turns +Z toward +X.
      const glm::vec3 direction(std::sin(angle), 0, std::cos(angle));
      const glm::vec3 ground(prop.center.x, 0, prop.center.z);
      const glm::vec3 start = ground - direction * (prop.reach + 1.5f);
      if (world.Penetration(start, capsule) > 0.0f) continue;  // another prop stands there
      float deepest = 0;
      std::vector<glm::vec3> path;
      Walk(world, start, direction * 3.5f, 0.25f, 12, &deepest, &path);
      for (size_t i = 1; i < path.size(); ++i) {
        EXPECT_FALSE(CrossesFootprint(prop, path[i - 1], path[i]))
            << "step " << i << " jumped across the prop at " << prop.center.x << ","
            << prop.center.z;
      }
      EXPECT_LE(deepest, 1e-4f);
      ++approaches;
    }
  }
  EXPECT_GT(approaches, 150);
}

TEST(GameCollision, TheBoundaryHoldsTheHeroInside) {
  const CollisionWorld world = WorldOf({}, 10.0f);
  glm::vec3 velocity(3.5f, 0, 0);
  const glm::vec3 end = world.Move({9, 0, 0}, velocity * 2.0f, Capsule{}, &velocity);
  EXPECT_NEAR(end.x, 9.7f, 1e-5f);
  EXPECT_EQ(velocity.x, 0.0f);
  EXPECT_GT(world.Penetration({10.5f, 0, 0}, Capsule{}), 0.7f);
}

TEST(GameCollision, ALowTreeCrownStopsTheHeadAndAHighOneDoesNot) {
  PropPlacement low;
  low.kind = PropKind::kCrown;
  low.shape = PropShape::kSphere;
  low.center = {0, 2.2f, 0};  // bottom at 1.2 m: the head meets it
  low.size = glm::vec3(2.0f);
  PropPlacement high = low;
  high.center = {0, 3.2f, 0};  // bottom at 2.2 m: above a 1.8 m hero
  const glm::vec3 run(0, 0, 3.5f);
  const CollisionWorld lowWorld = WorldOf({low});
  EXPECT_LT(Walk(lowWorld, {0, 0, -4}, run, 1.0f / 60.0f, 120).z, 0.0f);
  const CollisionWorld highWorld = WorldOf({high});
  EXPECT_GT(Walk(highWorld, {0, 0, -4}, run, 1.0f / 60.0f, 120).z, 2.0f);
}

TEST(GameCollision, EveryDrawnPropHasAColliderOfItsShape) {
  const WorldLayout layout = walker::MakeWorldLayout();
  CollisionWorld world;
  world.Build(layout, walker::kWorldHalfSize);
  ASSERT_EQ(world.Colliders().size(), layout.props.size());
  for (size_t i = 0; i < layout.props.size(); ++i) {
    const PropPlacement& prop = layout.props[i];
    const walker::Collider& collider = world.Colliders()[i];
    EXPECT_EQ(collider.kind, prop.kind);
    EXPECT_EQ(collider.center, prop.center);
    if (prop.shape == PropShape::kSphere) {
      EXPECT_EQ(collider.shape, walker::ColliderShape::kSphere);
      EXPECT_FLOAT_EQ(collider.radius, prop.size.x * 0.5f);
    } else {
      EXPECT_EQ(collider.shape, walker::ColliderShape::kBox);
      EXPECT_EQ(collider.halfSize, prop.size * 0.5f);
      EXPECT_EQ(collider.yaw, prop.yaw);
    }
  }
}

TEST(GameCollision, TheControllerCollidesAndRecordsItsDeepestPenetration) {
  const CollisionWorld world = WorldOf({Box({0, 1, 3}, {2, 2, 1})});
  walker::CharacterController controller;
  controller.SetCollision(&world, Capsule{});
  walker::MovementTuning tuning;
  walker::MoveIntent intent;
  intent.move = {0, 1};
  intent.run = true;
  for (int i = 0; i < 240; ++i) controller.Update(intent, tuning, 1.0f / 60.0f);
  EXPECT_NEAR(controller.Position().z, 3.0f - 0.5f - 0.3f, 1e-4f);
  EXPECT_LE(controller.MaxPenetration(), 1e-4f);
  EXPECT_LT(controller.Speed(), 0.01f);  // the wall took the velocity into it
}

// Runs the controller `steps` 60 Hz steps with `intent`, jumping on the steps `jumpAt` says.
struct DriveRecord {
  float lowestGrounded = 1e9f, highest = -1e9f, deepest = 0.0f;
  int airborneSteps = 0;
  std::vector<walker::JumpPhase> phases;
};

template <typename JumpWhen>
DriveRecord Drive(walker::CharacterController& controller, walker::MoveIntent intent, int steps,
                  JumpWhen jumpAt) {
  DriveRecord run;
  const walker::MovementTuning tuning;
  for (int i = 0; i < steps; ++i) {
    intent.jump = jumpAt(i, controller.Position());
    controller.Update(intent, tuning, 1.0f / 60.0f);
    run.highest = std::max(run.highest, controller.Position().y);
    if (!controller.Grounded()) ++run.airborneSteps;
    if (run.phases.empty() || run.phases.back() != controller.Phase()) {
      run.phases.push_back(controller.Phase());
    }
  }
  run.deepest = controller.MaxPenetration();
  return run;
}

walker::MoveIntent Forward(bool running) {
  walker::MoveIntent intent;
  intent.move = {0, 1};  // the camera looks along +Z
  intent.run = running;
  return intent;
}

const auto kNoJump = [](int, glm::vec3) { return false; };

// Five steps of 0.25 m by 0.4 m, rising toward +Z from z = 1, up to a landing 1.25 m high and 4 m
// deep.
CollisionWorld Stairs() {
  WorldLayout layout;
  for (int k = 0; k < 5; ++k) {
    const float height = 0.25f * (k + 1);
    layout.props.push_back(Box({0, height * 0.5f, 1.0f + 0.4f * (k + 0.5f)}, {2, height, 0.4f}));
  }
  layout.props.push_back(Box({0, 0.625f, 5.0f}, {2, 1.25f, 4.0f}));
  CollisionWorld world;
  world.Build(layout, 50.0f);
  return world;
}

TEST(GameClimb, StepsOfAQuarterMetreAreClimbedByWalking) {
  const CollisionWorld world = Stairs();
  walker::CharacterController controller;
  controller.SetCollision(&world, Capsule{});
  const DriveRecord run = Drive(controller, Forward(false), 200, kNoJump);
  EXPECT_NEAR(controller.Position().y, 1.25f, 1e-4f);  // on the landing
  EXPECT_GT(controller.Position().z, 3.5f);
  EXPECT_TRUE(controller.Grounded());
  EXPECT_EQ(run.airborneSteps, 0);  // each step was climbed, none jumped or fallen from
  EXPECT_LE(run.deepest, 1e-3f);
  // And back down, facing -Z, following the steps without leaving the ground.
  walker::MoveIntent back = Forward(false);
  back.move = {0, -1};
  const DriveRecord down = Drive(controller, back, 240, kNoJump);
  EXPECT_NEAR(controller.Position().y, 0.0f, 1e-4f);
  EXPECT_LT(controller.Position().z, 0.5f);
  EXPECT_EQ(down.airborneSteps, 0);
  EXPECT_LE(down.deepest, 1e-3f);
}

TEST(GameClimb, ARiserHigherThanTheStepHeightStopsTheHero) {
  const CollisionWorld world = WorldOf({Box({0, 0.2f, 2}, {2, 0.4f, 1})});
  walker::CharacterController controller;
  controller.SetCollision(&world, Capsule{});
  Drive(controller, Forward(true), 180, kNoJump);
  EXPECT_EQ(controller.Position().y, 0.0f);
  EXPECT_NEAR(controller.Position().z, 1.5f - 0.3f, 1e-3f);
  EXPECT_LE(controller.MaxPenetration(), 1e-3f);
}

TEST(GameClimb, ARampIsWalkedUpAndDownOnItsSurface) {
  // A slab 1.3 m thick tilted by atan(1.25 / 5), its top running from 1.25 m at z = 0 down to the
  // ground at z = 5: the world's ramp, walked up from its foot toward -Z.
  const float slope = std::atan2(1.25f, 5.0f);
  const glm::vec3 normal(0, std::cos(slope), std::sin(slope));
  const glm::vec3 center = glm::vec3(0, 0.625f, 2.5f) - normal * 0.65f;
  const float length = std::sqrt(25.0f + 1.25f * 1.25f);
  const CollisionWorld world =
      WorldOf({Box(center, {2, 1.3f, length}, 0.0f, slope), Box({0, 0.625f, -1}, {2, 1.25f, 2})});
  walker::CharacterController controller;
  controller.SetCollision(&world, Capsule{});
  controller.Teleport({0, 0, 6.5f}, 3.14159265f);
  walker::MoveIntent up = Forward(false);
  up.move = {0, -1};
  float worstGap = 0.0f;
  const walker::MovementTuning tuning;
  for (int i = 0; i < 360; ++i) {
    controller.Update(up, tuning, 1.0f / 60.0f);
    const glm::vec3 p = controller.Position();
    if (p.z > 0.5f && p.z < 4.5f) {
      // Over the slope, the feet follow its surface (the rounded bottom rests a little higher).
      const float surface = 1.25f * (5.0f - p.z) / 5.0f;
      worstGap = std::max(worstGap, std::fabs(p.y - surface));
      EXPECT_TRUE(controller.Grounded()) << p.z;
    }
  }
  EXPECT_LT(worstGap, 0.03f);
  EXPECT_NEAR(controller.Position().y, 1.25f, 1e-3f);  // walked onto the landing
  EXPECT_LT(controller.Position().z, 0.0f);
  EXPECT_LE(controller.MaxPenetration(), 1e-3f);
}

TEST(GameJump, AStandingJumpIsBallisticAndGoesThroughItsPhases) {
  const CollisionWorld world = WorldOf({});
  walker::CharacterController controller;
  controller.SetCollision(&world, Capsule{});
  const walker::MovementTuning tuning;
  const DriveRecord run =
      Drive(controller, walker::MoveIntent{}, 90, [](int i, glm::vec3) { return i == 0; });
  const float apex = tuning.jumpSpeed * tuning.jumpSpeed / (2.0f * tuning.gravity);
  EXPECT_NEAR(run.highest, apex, 0.06f);  // within a step's worth of the arc's top
  EXPECT_GT(run.highest, 0.85f);
  EXPECT_EQ(controller.Position(), glm::vec3(0.0f));  // back where it left, on the ground
  using walker::JumpPhase;
  const std::vector<JumpPhase> expected = {JumpPhase::kTakeOff, JumpPhase::kAirborne,
                                           JumpPhase::kLanding, JumpPhase::kNone};
  EXPECT_EQ(run.phases, expected);
  const float flight = 2.0f * tuning.jumpSpeed / tuning.gravity;
  EXPECT_NEAR(run.airborneSteps / 60.0f, flight, 2.0f / 60.0f);
}

TEST(GameJump, ARunningJumpKeepsItsMomentumAndLandsOnACrate) {
  // A crate 1 m high whose near face is at z = 2.5; the hero runs at it from z = -2 and jumps
  // 1.6 m before the face.
  const CollisionWorld world = WorldOf({Box({0, 0.5f, 3}, {1, 1, 1})});
  walker::CharacterController controller;
  controller.SetCollision(&world, Capsule{});
  controller.Teleport({0, 0, -2}, 0.0f);
  bool jumped = false;
  float speedAtApex = 0.0f, apex = -1.0f;
  const walker::MovementTuning tuning;
  walker::MoveIntent intent = Forward(true);
  for (int i = 0; i < 150; ++i) {
    intent.jump = !jumped && controller.Position().z >= 0.9f;
    jumped = jumped || intent.jump;
    if (controller.Position().z > 2.5f) intent.move = {0, 0};  // stop on the crate
    controller.Update(intent, tuning, 1.0f / 60.0f);
    if (controller.Position().y > apex) {
      apex = controller.Position().y;
      speedAtApex = controller.Speed();
    }
  }
  EXPECT_TRUE(jumped);
  EXPECT_NEAR(speedAtApex, tuning.runSpeed, 0.2f);    // the run's momentum carried into the air
  EXPECT_NEAR(controller.Position().y, 1.0f, 1e-4f);  // on the crate's top
  EXPECT_TRUE(controller.Grounded());
  EXPECT_GT(controller.Position().z, 2.5f);
  EXPECT_LE(controller.MaxPenetration(), 1e-3f);
  // Without the jump the crate stops the run at its face.
  walker::CharacterController walker;
  walker.SetCollision(&world, Capsule{});
  walker.Teleport({0, 0, -2}, 0.0f);
  Drive(walker, Forward(true), 150, kNoJump);
  EXPECT_EQ(walker.Position().y, 0.0f);
  EXPECT_NEAR(walker.Position().z, 2.5f - 0.3f, 1e-3f);
}

TEST(GameJump, WalkingOffAnEdgeFallsAndLands) {
  // A platform 1 m high ending at z = 1; the hero walks off it along +Z.
  const CollisionWorld world = WorldOf({Box({0, 0.5f, -2}, {4, 1, 6})});
  walker::CharacterController controller;
  controller.SetCollision(&world, Capsule{});
  controller.Teleport({0, 1, 0}, 0.0f);
  float previous = 1.0f;
  bool fell = false, rose = false;
  const walker::MovementTuning tuning;
  std::vector<walker::JumpPhase> phases;
  for (int i = 0; i < 120; ++i) {
    controller.Update(Forward(false), tuning, 1.0f / 60.0f);
    const float y = controller.Position().y;
    rose = rose || y > previous + 1e-6f;
    fell = fell || !controller.Grounded();
    if (phases.empty() || phases.back() != controller.Phase()) phases.push_back(controller.Phase());
    previous = y;
  }
  EXPECT_TRUE(fell);
  EXPECT_FALSE(rose);
  EXPECT_EQ(controller.Position().y, 0.0f);
  EXPECT_TRUE(controller.Grounded());
  EXPECT_GT(controller.Position().z, 1.5f);
  ASSERT_GE(phases.size(), 3u);
  EXPECT_EQ(phases[phases.size() - 3], walker::JumpPhase::kAirborne);
  EXPECT_EQ(phases[phases.size() - 2], walker::JumpPhase::kLanding);
  EXPECT_LE(controller.MaxPenetration(), 1e-3f);
}

}  // namespace
