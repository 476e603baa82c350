// Cross-fades and masked layers on the arm rig: a fade starts as the old clip and ends as the new
// one, a masked layer changes only the bones in its mask; BlendPoses' four-bone SSE2 blend gives
// the bits of BlendBone.

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "engine/animation/animated_model.h"
#include "engine/animation/pose_blend.h"
#include "unit/animation_rig.h"

namespace {

engine::GameTime Step(double seconds) {
  engine::GameTime time;
  time.elapsed = seconds;
  return time;
}

float MaxPaletteDifference(const engine::AnimatedModel& a, const engine::AnimatedModel& b) {
  float worst = 0.0f;
  for (size_t i = 0; i < a.BoneCount(); ++i) {
    worst = std::max(worst, rig::MaxDifference(a.BonesAnimation()[i], b.BonesAnimation()[i]));
  }
  return worst;
}

TEST(AnimationBlend, BlendBoneEndpointsAndHemisphere) {
  const engine::BoneTransform a = rig::Bone({0, 0, 0}, 0.0f);
  const engine::BoneTransform b = rig::Bone({2, 4, 0}, rig::kQuarterTurn, {0, 0, 1}, {3, 3, 3});
  engine::BoneTransform out = engine::BlendBone(a, b, 0.0f);
  EXPECT_EQ(out.translation, a.translation);
  EXPECT_EQ(out.rotation, a.rotation);
  out = engine::BlendBone(a, b, 1.0f);
  EXPECT_EQ(out.translation, b.translation);
  EXPECT_EQ(out.scale, b.scale);
  out = engine::BlendBone(a, b, 0.5f);
  EXPECT_NEAR(out.translation.x, 1.0f, 1e-6f);
  EXPECT_NEAR(out.scale.y, 2.0f, 1e-6f);
  EXPECT_NEAR(2.0f * std::acos(out.rotation.w), rig::kQuarterTurn / 2, 1e-4f);

  // -q is the same rotation as q: blending toward it must not swing through the long way round.
  engine::BoneTransform negated = b;
  negated.rotation = -b.rotation;
  const engine::BoneTransform viaNegated = engine::BlendBone(a, negated, 0.5f);
  EXPECT_LT(rig::MaxDifference(viaNegated.ToMatrix(), out.ToMatrix()), 1e-5f);
}

TEST(AnimationBlend, BlendPosesGivesTheBitsOfBlendBoneFourAtATime) {
  // 23 bones: five groups of four on the SSE2 path and three blended one by one. Rotations in
  // both hemispheres, two zero ones (whose blend is zero, so the first pose's is kept), weights in
  // and out of [0, 1] through the mask, and the output aliasing either input.
  std::mt19937 random(11);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  const size_t count = 23;
  std::vector<engine::BoneTransform> a(count), b(count);
  std::vector<float> mask(count);
  const float weights[] = {0.0f, 1.0f, -0.25f, 1.5f, 0.3f, 0.5f, 0.999f, 1e-7f};
  for (size_t i = 0; i < count; ++i) {
    for (engine::BoneTransform* pose : {&a[i], &b[i]}) {
      pose->translation = glm::vec3(unit(random), unit(random), unit(random)) * 3.0f;
      pose->rotation =
          glm::normalize(glm::vec4(unit(random), unit(random), unit(random), unit(random)));
      pose->scale = glm::vec3(1.0f + unit(random), 1.0f, 2.0f);
    }
    mask[i] = weights[i % 8] * 2.0f;
  }
  a[6].rotation = glm::vec4(0.0f);
  b[6].rotation = glm::vec4(0.0f);
  std::vector<engine::BoneTransform> expected(count), got(count);
  for (size_t i = 0; i < count; ++i) expected[i] = engine::BlendBone(a[i], b[i], 0.5f * mask[i]);
  engine::BlendPoses(a.data(), b.data(), mask.data(), 0.5f, count, got.data());
  EXPECT_EQ(std::memcmp(got.data(), expected.data(), sizeof(engine::BoneTransform) * count), 0);
  std::vector<engine::BoneTransform> intoA = a, intoB = b;
  engine::BlendPoses(intoA.data(), b.data(), mask.data(), 0.5f, count, intoA.data());
  engine::BlendPoses(a.data(), intoB.data(), mask.data(), 0.5f, count, intoB.data());
  EXPECT_EQ(std::memcmp(intoA.data(), expected.data(), sizeof(engine::BoneTransform) * count), 0);
  EXPECT_EQ(std::memcmp(intoB.data(), expected.data(), sizeof(engine::BoneTransform) * count), 0);
  EXPECT_EQ(got[6].rotation, glm::vec4(0.0f));  // a zero blend keeps the first pose's
  EXPECT_EQ(got[0].rotation, a[0].rotation);    // weight 0
  EXPECT_EQ(got[1].rotation, b[1].rotation);    // weight 1
}

TEST(AnimationBlend, CrossFadeEndpointsEqualThePureClips) {
  auto data = rig::ArmModel();
  engine::AnimatedModel fading(nullptr), pureOld(nullptr), pureNew(nullptr);
  fading.Load(data);
  pureOld.Load(data);
  pureNew.Load(data);
  ASSERT_TRUE(fading.Play("bend"));
  ASSERT_TRUE(pureOld.Play("bend"));
  fading.Update(Step(0.5));
  pureOld.Update(Step(0.5));

  ASSERT_TRUE(fading.CrossFade("slide", 1.0f));
  ASSERT_TRUE(pureNew.Play("slide"));
  fading.UpdateAnimation();
  pureNew.UpdateAnimation();
  EXPECT_TRUE(fading.Fading());
  EXPECT_FLOAT_EQ(fading.FadeWeight(), 0.0f);
  EXPECT_LT(MaxPaletteDifference(fading, pureOld), 1e-6f);  // start: the old clip
  EXPECT_GT(MaxPaletteDifference(fading, pureNew), 0.1f);

  // Halfway it is neither clip.
  fading.Update(Step(0.5));
  pureOld.Update(Step(0.5));
  pureNew.Update(Step(0.5));
  EXPECT_NEAR(fading.FadeWeight(), 0.5f, 1e-6f);
  EXPECT_GT(MaxPaletteDifference(fading, pureOld), 0.05f);
  EXPECT_GT(MaxPaletteDifference(fading, pureNew), 0.05f);
  // Halfway the root is halfway between slide (x = 0.5 at t = 0.5) and bend's root (x = 0).
  EXPECT_NEAR(rig::Position(fading.BoneAbsolute(0)).x, 0.25f, 1e-5f);

  // End: the new clip, and the old one is gone.
  fading.Update(Step(0.5));
  pureNew.Update(Step(0.5));
  EXPECT_FALSE(fading.Fading());
  EXPECT_EQ(fading.CurrentClip(), 1);
  EXPECT_NEAR(fading.CurrentTime(), pureNew.CurrentTime(), 1e-6f);
  EXPECT_LT(MaxPaletteDifference(fading, pureNew), 1e-6f);
}

TEST(AnimationBlend, CrossFadeDuringACrossFadeDoesNotJump) {
  auto data = rig::ArmModel();
  engine::AnimatedModel model(nullptr), pureWave(nullptr);
  model.Load(data);
  pureWave.Load(data);
  ASSERT_TRUE(model.Play("bend"));
  model.Update(Step(0.5));
  ASSERT_TRUE(model.CrossFade("slide", 1.0f));
  model.Update(Step(0.4));  // 40% of the way from bend to slide
  const std::vector<glm::mat4> before = model.BonesAbsolute();

  ASSERT_TRUE(model.CrossFade("wave", 0.5f));
  EXPECT_TRUE(model.Fading());
  EXPECT_EQ(model.FadeFromClip(), -1);  // from the snapshot
  model.UpdateAnimation();
  for (size_t bone = 0; bone < before.size(); ++bone) {
    EXPECT_LT(rig::MaxDifference(before[bone], model.BonesAbsolute()[bone]), 1e-6f) << bone;
  }
  ASSERT_TRUE(pureWave.Play("wave"));
  for (int frame = 0; frame < 6; ++frame) {
    model.Update(Step(0.1));
    pureWave.Update(Step(0.1));
  }
  EXPECT_FALSE(model.Fading());
  EXPECT_LT(MaxPaletteDifference(model, pureWave), 1e-6f);
}

TEST(AnimationBlend, MaskedLayerChangesOnlyTheMaskedBones) {
  auto data = rig::ArmModel();
  const std::vector<float> lowerOnly = engine::SubtreeMask(data->skeleton, 2);
  EXPECT_EQ(lowerOnly, (std::vector<float>{0.0f, 0.0f, 1.0f}));
  EXPECT_EQ(engine::SubtreeMask(data->skeleton, 1, 0.5f), (std::vector<float>{0.0f, 0.5f, 0.5f}));
  EXPECT_EQ(engine::SubtreeMask(data->skeleton, 7), (std::vector<float>{0.0f, 0.0f, 0.0f}));

  engine::AnimatedModel layered(nullptr), base(nullptr), wave(nullptr);
  for (engine::AnimatedModel* model : {&layered, &base, &wave}) model->Load(data);
  ASSERT_TRUE(layered.Play("bend"));
  ASSERT_TRUE(base.Play("bend"));
  ASSERT_TRUE(wave.Play("wave"));
  ASSERT_TRUE(layered.SetLayer(2, lowerOnly));
  EXPECT_FALSE(layered.SetLayer(2, {1.0f}));  // wrong mask size
  for (int frame = 0; frame < 20; ++frame) {
    for (engine::AnimatedModel* model : {&layered, &base, &wave}) model->Update(Step(0.037));
    // Bones outside the mask move with the base clip, the masked bone with the layer's local pose.
    EXPECT_LT(rig::MaxDifference(layered.Bones()[0], base.Bones()[0]), 1e-6f);
    EXPECT_LT(rig::MaxDifference(layered.Bones()[1], base.Bones()[1]), 1e-6f);
    EXPECT_LT(rig::MaxDifference(layered.Bones()[2], wave.Bones()[2]), 1e-6f);
  }
  EXPECT_GT(rig::MaxDifference(wave.Bones()[2], base.Bones()[2]), 0.1f);  // the test can tell

  layered.SetLayerWeight(0.0f);
  layered.UpdateAnimation();
  EXPECT_LT(rig::MaxDifference(layered.Bones()[2], base.Bones()[2]), 1e-6f);
  layered.ClearLayer();
  EXPECT_EQ(layered.LayerClip(), -1);
}

}  // namespace
