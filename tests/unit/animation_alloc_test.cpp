// An AnimatedModel's update (sampling, blending, custom transforms, foot IK, crowds) allocates
// nothing. Its palette's upload and draw are held to the same in the GL tests
// (animated_effect_test).

#include <vector>

#include <gtest/gtest.h>

#include "engine/animation/animated_model.h"
#include "engine/animation/crowd.h"
#include "engine/animation/foot_ik.h"
#include "engine/animation/leg_finder.h"
#include "engine/animation/pose_blend.h"
#include "support/allocation_counter.h"
#include "unit/animation_rig.h"

namespace {

using testing_support::AllocationCounter;

engine::GameTime Step(double seconds) {
  engine::GameTime time;
  time.elapsed = seconds;
  return time;
}

TEST(AnimationAllocation, CounterSeesAllocations) {
  long count = 0;
  {
    AllocationCounter counter;
    std::vector<int> values(100);
    values[7] = 1;
    count = counter.Count();
  }
  EXPECT_GE(count, 1);
}

TEST(AnimationAllocation, UpdateAllocatesNothing) {
  auto data = rig::ArmModel();
  for (engine::SamplerKind kind :
       {engine::SamplerKind::kInterpolating, engine::SamplerKind::kReference}) {
    engine::AnimatedModel model(nullptr);
    model.Load(data);
    model.SetSampler(kind);
    ASSERT_TRUE(model.Play("bend"));
    model.Update(Step(0.3));
    ASSERT_TRUE(model.CrossFade("slide", 0.5f));
    ASSERT_TRUE(model.SetLayer(2, engine::SubtreeMask(data->skeleton, 2)));
    model.SetBoneTransform(1, glm::rotate(glm::mat4(1.0f), 0.3f, glm::vec3(1, 0, 0)));
    const glm::mat4 before = model.BoneAbsolute(2);

    AllocationCounter counter;
    for (int frame = 0; frame < 300; ++frame) {
      model.Update(Step(1.0 / 60.0));
      if (frame == 100) model.Seek(0.1f);  // a seek takes the binary-search path
      // Clip changes as a game makes them inside its update: samplers rebind in place.
      if (frame == 150) {
        ASSERT_TRUE(model.CrossFade("wave", 0.2f));
      }
      if (frame == 220) {
        ASSERT_TRUE(model.Play("step"));
      }
    }
    EXPECT_EQ(counter.Count(), 0) << "sampler " << static_cast<int>(kind);
    EXPECT_GT(rig::MaxDifference(before, model.BoneAbsolute(2)), 1e-3f);  // it did animate
  }
}

// Foot IK runs inside the update: with a ground to query it still allocates nothing.
TEST(AnimationAllocation, FootIkAllocatesNothing) {
  class Steps : public engine::GroundQuery {
   public:
    engine::GroundSample Below(const glm::vec3& point, float) const override {
      return {true, point.x > 0.0f ? 0.2f : -0.1f, glm::vec3(0.0f, 1.0f, 0.0f)};
    }
  } steps;
  auto data = rig::LegsModel();
  engine::AnimatedModel model(nullptr);
  model.Load(data);
  engine::FootIk ik;
  ASSERT_TRUE(ik.Bind(data->skeleton, engine::FindLegs(data->skeleton), 0.0f));
  ik.SetGround(&steps);
  model.SetPoseSolver(&ik);
  model.Update(Step(1.0 / 60.0));
  AllocationCounter counter;
  for (int frame = 0; frame < 300; ++frame) {
    ik.Advance(frame < 150 ? 4.0f : 1.0f, true, 1.0f / 60.0f);  // faded out, then back in
    model.Update(Step(1.0 / 60.0));
  }
  EXPECT_EQ(counter.Count(), 0);
  EXPECT_NEAR(ik.PelvisOffset(), -0.1f, 1e-5f);  // it did lower the pelvis
}

// A crowd's update, on the caller or on a pool of worker threads, allocates nothing once the pool
// has been used (the first update sizes each thread's scratch).
TEST(AnimationAllocation, CrowdUpdateAllocatesNothing) {
  engine::Crowd crowd(rig::ArmModel(), 500);
  for (int i = 0; i < 500; ++i) crowd.Add(i % 4, 0.01f * i, 1.0f + 0.001f * i, glm::mat4(1.0f));
  engine::CrowdWorkers workers(2);
  crowd.Update(1.0f / 60.0f, &workers);
  const glm::mat4 before =
      engine::ToMat4(crowd.Palette(4)[1]);  // instance 4 plays "bend", which turns bone 1

  AllocationCounter counter;
  for (int frame = 0; frame < 100; ++frame) {
    crowd.Update(1.0f / 60.0f, frame % 2 ? &workers : nullptr);
    if (frame == 50) crowd.Play(7, 2, 0.2f);  // a clip change rebinds cursors in place
  }
  EXPECT_EQ(counter.Count(), 0);
  EXPECT_GT(rig::MaxDifference(before, engine::ToMat4(crowd.Palette(4)[1])),
            1e-3f);  // it did animate
}

}  // namespace
