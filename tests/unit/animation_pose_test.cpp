// Local-to-absolute, palette, parent matrix and custom bone transforms on the hand-made arm rig,
// against hand-computed positions.

#include <stdexcept>

#include <gtest/gtest.h>

#include "engine/animation/animated_model.h"
#include "engine/animation/pose.h"
#include "engine/content/content_error.h"
#include "engine/content/skeleton_validation.h"
#include "unit/animation_rig.h"

namespace {

void ExpectNear(const glm::vec3& actual, const glm::vec3& expected, float tolerance = 1e-5f) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

TEST(AnimationPose, LocalToAbsoluteVisitsParentsFirst) {
  const engine::AnimatedModelData skeleton =
      engine::AnimatedModelData::Build(rig::ArmSkeleton(), "arm");
  glm::mat4 local[3];
  engine::PoseToMatrices(skeleton.BonesBindPose().data(), nullptr, 3, local);
  // Bend the upper bone a quarter turn about Z: lower's offset (1,0,0) turns to (0,1,0).
  local[1] = rig::Bone({0, 2, 0}, rig::kQuarterTurn).ToMatrix();
  glm::mat4 absolute[3];
  engine::LocalToAbsolute(skeleton.BonesParent().data(), local, 3, glm::mat4(1.0f), absolute);
  ExpectNear(rig::Position(absolute[0]), {0, 1, 0});
  ExpectNear(rig::Position(absolute[1]), {0, 3, 0});
  ExpectNear(rig::Position(absolute[2]), {0, 4, 0});
  // The lower bone inherits the rotation: its local +X now points along model +Y.
  ExpectNear(glm::vec3(absolute[2] * glm::vec4(1, 0, 0, 0)), {0, 1, 0});
}

TEST(AnimationPose, PaletteIsAbsoluteTimesInverseBind) {
  const engine::AnimatedModelData skeleton =
      engine::AnimatedModelData::Build(rig::ArmSkeleton(), "arm");
  glm::mat4 local[3], absolute[3], palette[3];
  engine::PoseToMatrices(skeleton.BonesBindPose().data(), nullptr, 3, local);
  engine::LocalToAbsolute(skeleton.BonesParent().data(), local, 3, glm::mat4(1.0f), absolute);
  engine::ComputePalette(absolute, skeleton.BonesInverseBindPose().data(), 3, palette);
  for (int i = 0; i < 3; ++i) EXPECT_LT(rig::MaxDifference(palette[i], glm::mat4(1.0f)), 1e-6f);

  local[1] = rig::Bone({0, 2, 0}, rig::kQuarterTurn).ToMatrix();
  engine::LocalToAbsolute(skeleton.BonesParent().data(), local, 3, glm::mat4(1.0f), absolute);
  engine::ComputePalette(absolute, skeleton.BonesInverseBindPose().data(), 3, palette);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(rig::MaxDifference(palette[i], absolute[i] * skeleton.BonesInverseBindPose()[i]),
              1e-6f);
  }
  // A bind-pose vertex at the lower joint, (1,3,0), follows the joint to (0,4,0); one a unit
  // further along the lower bone, (2,3,0), ends at (0,5,0).
  ExpectNear(glm::vec3(palette[2] * glm::vec4(1, 3, 0, 1)), {0, 4, 0});
  ExpectNear(glm::vec3(palette[2] * glm::vec4(2, 3, 0, 1)), {0, 5, 0});
  // The root did not move, so its palette entry stays identity.
  EXPECT_LT(rig::MaxDifference(palette[0], glm::mat4(1.0f)), 1e-6f);
}

TEST(AnimationPose, ValidateHierarchyRejectsChildBeforeParent) {
  const int32_t good[] = {engine::kNoParent, 0, 1, 0, engine::kNoParent, 4};
  EXPECT_EQ(engine::ValidateHierarchy(good, 6), "");
  const int32_t forward[] = {engine::kNoParent, 2, 0};
  EXPECT_NE(engine::ValidateHierarchy(forward, 3).find("bone 1"), std::string::npos);
  const int32_t self[] = {engine::kNoParent, 1};
  EXPECT_NE(engine::ValidateHierarchy(self, 2), "");
  const int32_t negative[] = {engine::kNoParent, -7};
  EXPECT_NE(engine::ValidateHierarchy(negative, 2), "");
}

// The one check of a skeleton runs when it is built; a runtime model that exists is consistent, so
// AnimatedModel::Load and Crowd check nothing more.
TEST(AnimationPose, BuildRejectsInconsistentSkeletons) {
  const engine::RawAnimatedModel good = rig::ArmModel()->skeleton.ToRaw();
  auto expectRefused = [](engine::RawAnimatedModel raw, const std::string& words) {
    try {
      engine::AnimatedModelData::Build(std::move(raw), "arm.model");
      ADD_FAILURE() << "accepted a skeleton that should mention '" << words << "'";
    } catch (const engine::ContentError& error) {
      EXPECT_EQ(error.File(), "arm.model");
      EXPECT_NE(error.Problem().find(words), std::string::npos) << error.what();
    }
  };
  engine::RawAnimatedModel broken = good;
  broken.bonesParent[1] = 2;
  expectRefused(broken, "bone 1");

  engine::RawAnimatedModel badTrack = good;
  badTrack.animations[0].tracks[0].bone = 9;
  expectRefused(badTrack, "bend");

  engine::RawAnimatedModel shortValues = good;
  // The last track's values now run past the end of the clip's pool.
  shortValues.animations[1].keyValues.pop_back();
  expectRefused(shortValues, "outside the clip's pools");

  engine::RawAnimatedModel unsorted = good;
  engine::AnimationData& unsortedClip = unsorted.animations[0];
  std::swap(unsortedClip.Times(unsortedClip.tracks[0])[0],
            unsortedClip.Times(unsortedClip.tracks[0])[2]);
  expectRefused(unsorted, "unsorted");

  engine::RawAnimatedModel shortBind = good;
  shortBind.bonesBindPose.pop_back();
  expectRefused(shortBind, "bone count");

  EXPECT_EQ(engine::AnimatedModelData::Build(good, "arm.model").BoneCount(), 3u);

  auto badVertex = rig::ArmModel();
  badVertex->vertices.resize(1);
  badVertex->vertices[0].joints[2] = 3;
  EXPECT_NE(engine::ValidateModel(*badVertex).find("vertex 0"), std::string::npos);
  EXPECT_EQ(engine::ValidateModel(*rig::ArmModel()), "");

  engine::AnimatedModel model(nullptr);
  EXPECT_THROW(model.Load(std::shared_ptr<const engine::ModelData>()), std::invalid_argument);
}

TEST(AnimationPose, ParentMatrixMovesEveryBone) {
  engine::AnimatedModel model(nullptr);
  model.Load(rig::ArmModel());
  const glm::mat4 parent = glm::translate(glm::mat4(1.0f), glm::vec3(5, 0, -2));
  model.SetParent(parent);
  model.UpdateAnimation();
  ExpectNear(rig::Position(model.BoneAbsolute(0)), {5, 1, -2});
  ExpectNear(rig::Position(model.BoneAbsolute(2)), {6, 3, -2});
  // The palette carries the parent matrix too: a bind vertex lands moved by it.
  ExpectNear(glm::vec3(model.BonesAnimation()[1] * glm::vec4(0, 3, 0, 1)), {5, 3, -2});

  const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), rig::kQuarterTurn, glm::vec3(0, 1, 0));
  model.SetParent(turn);
  model.UpdateAnimation();
  ExpectNear(rig::Position(model.BoneAbsolute(2)), {0, 3, -1});  // +X turns to -Z about +Y
}

TEST(AnimationPose, BoneTransformTurnsTheBoneInItsOwnFrame) {
  for (engine::SamplerKind kind :
       {engine::SamplerKind::kInterpolating, engine::SamplerKind::kReference}) {
    engine::AnimatedModel model(nullptr);
    model.Load(rig::ArmModel());
    model.SetSampler(kind);
    model.SetBoneTransform(1, glm::rotate(glm::mat4(1.0f), rig::kQuarterTurn, glm::vec3(0, 0, 1)));
    model.UpdateAnimation();
    // The upper joint stays where it is; its child swings about it.
    ExpectNear(rig::Position(model.BoneAbsolute(1)), {0, 3, 0});
    ExpectNear(rig::Position(model.BoneAbsolute(2)), {0, 4, 0});
    EXPECT_LT(
        rig::MaxDifference(model.Bones()[1], rig::Bone({0, 2, 0}, rig::kQuarterTurn).ToMatrix()),
        1e-6f);

    // On top of an animation: bend at t=1 is already a quarter turn, the custom one adds another.
    ASSERT_TRUE(model.Play("bend"));
    model.Seek(1.0f);
    model.UpdateAnimation();
    ExpectNear(rig::Position(model.BoneAbsolute(2)), {-1, 3, 0});

    model.SetBoneTransform(1, glm::mat4(1.0f));
    model.UpdateAnimation();
    ExpectNear(rig::Position(model.BoneAbsolute(2)), {0, 4, 0});
    EXPECT_EQ(model.BoneIndex("lower"), 2);
    EXPECT_EQ(model.BoneIndex("missing"), -1);
    EXPECT_LT(rig::MaxDifference(model.BoneAbsolute(-1), glm::mat4(1.0f)), 0.0f + 1e-9f);
  }
}

}  // namespace
