// Look-at, bone attachments, CPU skinning and ground-speed estimates on small hand-made rigs.

#include <cmath>

#include <gtest/gtest.h>

#include "engine/animation/animated_model.h"
#include "engine/animation/bone_attachment.h"
#include "engine/animation/cpu_skinning.h"
#include "engine/animation/ground_speed.h"
#include "engine/animation/look_at.h"
#include "unit/animation_rig.h"

namespace {

void ExpectNear(const glm::vec3& actual, const glm::vec3& expected, float tolerance = 1e-5f) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

float AngleBetween(const glm::vec3& a, const glm::vec3& b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f));
}

// The lower bone as a head looking along its +Z, with +Y up.
TEST(AnimationLookAt, TurnsTowardTheTargetWithinLimits) {
  engine::AnimatedModel model(nullptr);
  model.Load(rig::ArmModel());
  const glm::vec3 forward(0, 0, 1), up(0, 1, 0);
  engine::LookAtLimits limits;
  limits.maxYaw = 1.0f;
  limits.maxPitch = 0.5f;

  // The head sits at (1,3,0). A target up-left-ahead, inside the limits.
  const glm::vec3 target(2.0f, 3.5f, 3.0f);
  engine::AimBone(model, 2, target, forward, up, limits);
  model.UpdateAnimation();
  const glm::mat4 head = model.BoneAbsolute(2);
  const glm::vec3 looking = glm::vec3(head * glm::vec4(forward, 0.0f));
  EXPECT_LT(AngleBetween(looking, target - rig::Position(head)), 1e-4f);
  ExpectNear(rig::Position(head), {1, 3, 0});  // it turns about its own pivot

  // Aiming again from the aimed pose gives the same transform: no frame-to-frame feedback.
  const glm::mat4 first = model.CustomBoneTransform(2);
  engine::AimBone(model, 2, target, forward, up, limits);
  EXPECT_LT(rig::MaxDifference(first, model.CustomBoneTransform(2)), 1e-5f);

  // Straight to the side (yaw pi/2) and well above (pitch 45 degrees): both clamp.
  engine::AimBone(model, 2, glm::vec3(1, 3, 0) + glm::vec3(5, 5 * std::sqrt(2.0f), 0), forward, up,
                  limits);
  model.UpdateAnimation();
  const glm::vec3 clamped = glm::vec3(model.BoneAbsolute(2) * glm::vec4(forward, 0.0f));
  EXPECT_NEAR(std::atan2(clamped.x, clamped.z), limits.maxYaw, 1e-4f);
  EXPECT_NEAR(std::asin(clamped.y), limits.maxPitch, 1e-4f);
}

TEST(AnimationLookAt, DegenerateInputsGiveIdentity) {
  const engine::LookAtLimits limits;
  const glm::vec3 forward(0, 0, 1), up(0, 1, 0);
  // A bone collapsed to zero scale, and a target at the bone's own pivot.
  EXPECT_EQ(engine::LookAtTransform(glm::mat4(0.0f), glm::vec3(1, 2, 3), forward, up, limits),
            glm::mat4(1.0f));
  EXPECT_EQ(engine::LookAtTransform(glm::mat4(1.0f), glm::vec3(0.0f), forward, up, limits),
            glm::mat4(1.0f));
  engine::AnimatedModel model(nullptr);
  model.Load(rig::ArmModel());
  model.SetBoneTransform(2, glm::mat4(0.0f));
  model.UpdateAnimation();
  engine::AimBone(model, 2, glm::vec3(5, 5, 5), forward, up, limits);
  const glm::mat4 aimed = model.CustomBoneTransform(2);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_TRUE(std::isfinite(aimed[c][r]));
  engine::AimBone(model, 17, glm::vec3(1), forward, up, limits);  // out of range: ignored
}

TEST(AnimationAttachment, FollowsTheBoneWithItsOffset) {
  engine::AnimatedModel model(nullptr);
  model.Load(rig::ArmModel());
  ASSERT_TRUE(model.Play("bend"));
  model.Seek(1.0f);
  model.UpdateAnimation();
  const glm::mat4 world = glm::translate(glm::mat4(1.0f), glm::vec3(10, 0, 0));

  const engine::BoneAttachment sword =
      engine::AttachToBone(model, "lower", glm::translate(glm::mat4(1.0f), glm::vec3(0.5f, 0, 0)));
  ASSERT_EQ(sword.bone, 2);
  // lower is at (0,4,0) with its +X turned to +Y; half a unit along it, then moved by the world.
  ExpectNear(rig::Position(sword.World(model, world)), {10, 4.5f, 0});

  // A prop modelled at the lower joint's bind position (1,3,0) in bind space moves with the joint.
  const engine::BoneAttachment hat = engine::AttachInBindSpace(model, "lower");
  ExpectNear(glm::vec3(hat.World(model, world) * glm::vec4(1, 3, 0, 1)), {10, 4, 0});
  ExpectNear(glm::vec3(hat.World(model, world) * glm::vec4(2, 3, 0, 1)), {10, 5, 0});

  const engine::BoneAttachment nowhere = engine::AttachToBone(model, "tail", glm::mat4(1.0f));
  EXPECT_EQ(nowhere.bone, -1);
  EXPECT_LT(rig::MaxDifference(nowhere.World(model, world), world), 1e-6f);
}

TEST(AnimationSkinning, BlendsFourPaletteMatricesLikeTheShader) {
  const glm::mat4 palette[3] = {
      glm::mat4(1.0f), glm::translate(glm::mat4(1.0f), glm::vec3(2, 0, 0)),
      glm::rotate(glm::mat4(1.0f), rig::kQuarterTurn, glm::vec3(0, 0, 1))};
  engine::SkinnedVertex vertices[3];
  vertices[0].position = {1, 0, 0};
  vertices[0].normal = {1, 0, 0};
  vertices[0].joints[0] = 2;
  vertices[0].weights = {1, 0, 0, 0};
  vertices[1].position = {1, 0, 0};
  vertices[1].joints[0] = 0;
  vertices[1].joints[1] = 1;
  vertices[1].weights = {0.5f, 0.5f, 0, 0};
  // The fourth weight is 1 - (0.25 + 0 + 0), whatever the file stored.
  vertices[2].position = {0, 0, 0};
  vertices[2].joints[0] = 0;
  vertices[2].joints[3] = 1;
  vertices[2].weights = {0.25f, 0.0f, 0.0f, 123.0f};

  glm::vec3 positions[3], normals[3];
  engine::SkinVertices(vertices, 3, palette, 3, positions, normals);
  ExpectNear(positions[0], {0, 1, 0});
  ExpectNear(normals[0], {0, 1, 0});
  ExpectNear(positions[1], {2, 0, 0});
  ExpectNear(positions[2], {1.5f, 0, 0});

  // Through a whole model: the rig bent at t=1 moves a vertex on the lower bone to (0,5,0).
  engine::AnimatedModel model(nullptr);
  model.Load(rig::ArmModel());
  model.Play("bend");
  model.Seek(1.0f);
  model.UpdateAnimation();
  engine::SkinnedVertex tip;
  tip.position = {2, 3, 0};
  tip.joints[0] = 2;
  glm::vec3 skinned;
  engine::SkinVertices(&tip, 1, model.BonesAnimation().data(), model.BoneCount(), &skinned,
                       nullptr);
  ExpectNear(skinned, {0, 5, 0});
}

// Two feet hanging from a root: each is planted (y = 0) sliding back from z = +0.5 to -0.5 for one
// second, then lifted (y = 0.3) and swung forward; the other foot does the opposite. The ground
// speed is therefore 1 unit per second.
engine::AnimatedModelData WalkingFeet() {
  engine::RawAnimatedModel skeleton;
  skeleton.boneNames = {"hips", "left", "right"};
  skeleton.bonesParent = {engine::kNoParent, 0, 0};
  skeleton.bonesBindPose = {rig::Bone({0, 1, 0}), rig::Bone({0, -1, 0}), rig::Bone({0, -1, 0})};
  skeleton.bonesInverseBindPose.assign(3, glm::mat4(1.0f));
  engine::AnimationData walk;
  walk.name = "walk";
  std::vector<float> times;
  std::vector<engine::BoneTransform> left, right;
  for (int k = 0; k <= 20; ++k) {
    const float t = 0.1f * k;
    times.push_back(t);
    const bool firstHalf = t <= 1.0f + 1e-6f;
    const float planted = firstHalf ? 0.5f - t : -0.5f + (t - 1.0f);  // z of the left foot
    const float height = firstHalf ? 0.0f : 0.3f * std::sin((t - 1.0f) * 3.14159265f);
    left.push_back(rig::Bone({0, -1 + height, planted}));
    const float otherHeight = firstHalf ? 0.3f * std::sin(t * 3.14159265f) : 0.0f;
    right.push_back(rig::Bone({0, -1 + otherHeight, -planted}));
  }
  rig::AddBoneKeys(walk, 1, times, left);
  rig::AddBoneKeys(walk, 2, times, right);

  engine::AnimationData travel;
  travel.name = "travel";
  rig::AddBoneKeys(travel, 0, {0.0f, 2.0f}, {rig::Bone({0, 1, 0}), rig::Bone({0, 1, 3})});
  rig::SortClip(walk);
  rig::SortClip(travel);
  skeleton.animations = {walk, travel};
  return engine::AnimatedModelData::Build(std::move(skeleton), "WalkingFeet");
}

TEST(AnimationGroundSpeed, FromPlantedFootAndFromRootMotion) {
  const engine::AnimatedModelData skeleton = WalkingFeet();
  const engine::PoseRig rig = engine::PoseRig::Build(skeleton);
  const int32_t feet[] = {1, 2};
  EXPECT_NEAR(engine::FootContactSpeed(rig, 0, feet, 2), 1.0f, 0.02f);
  EXPECT_NEAR(engine::RootMotionSpeed(rig, 1, 0), 1.5f, 1e-5f);
  EXPECT_EQ(engine::RootMotionSpeed(rig, 0, 0), 0.0f);  // walk does not move the hips
  EXPECT_EQ(engine::FootContactSpeed(rig, 5, feet, 2), 0.0f);
  // In place, the feet give the speed; travelling, the root's displacement does.
  EXPECT_NEAR(engine::EstimateGroundSpeed(rig, 0, 0, feet, 2), 1.0f, 0.02f);
  EXPECT_NEAR(engine::EstimateGroundSpeed(rig, 1, 0, feet, 2), 1.5f, 1e-5f);
  const int32_t badFoot[] = {1, 40};
  EXPECT_EQ(engine::FootContactSpeed(rig, 0, badFoot, 2), 0.0f);
}

}  // namespace
