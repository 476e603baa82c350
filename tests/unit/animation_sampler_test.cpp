// Samplers and playback on the hand-made arm rig: key search, interpolation modes, agreement with
// the chapter's reference sampler at key times, looping, speed, pause, seek and the loop seam.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "engine/animation/animated_model.h"
#include "engine/animation/track_sampler.h"
#include "unit/animation_rig.h"

namespace {

engine::GameTime Step(double seconds) {
  engine::GameTime time;
  time.elapsed = seconds;
  return time;
}

float RotationAngle(const engine::BoneTransform& bone) {
  return 2.0f * std::acos(std::min(1.0f, std::fabs(bone.rotation.w)));
}

TEST(AnimationSampler, FindKeyFromAnyHint) {
  const float times[] = {0.0f, 0.5f, 1.0f, 1.5f, 2.0f, 4.0f, 8.0f};
  const uint32_t count = 7;
  std::mt19937 random(7);
  std::uniform_real_distribution<float> anyTime(-1.0f, 9.0f);
  for (int i = 0; i < 2000; ++i) {
    const float t = anyTime(random);
    uint32_t expected = 0;
    for (uint32_t k = 0; k < count; ++k)
      if (times[k] <= t) expected = k;
    for (uint32_t hint : {0u, 2u, 6u, 40u}) {
      EXPECT_EQ(engine::FindKey(times, count, t, hint), expected) << "t=" << t << " hint=" << hint;
    }
  }
  EXPECT_EQ(engine::FindKey(times, count, 1.0f, 0), 2u);  // exactly on a key
  EXPECT_EQ(engine::FindKey(times, 0, 1.0f, 3), 0u);
}

TEST(AnimationSampler, CursorsMatchAFreshSearchWhateverTheOrder) {
  auto model = rig::ArmModel();
  const engine::AnimationData& clip = model->skeleton.Animations()[0];
  engine::TrackSampler playing;
  playing.Bind(&clip);
  std::mt19937 random(11);
  std::uniform_real_distribution<float> anyTime(0.0f, clip.duration);
  float t = 0.0f;
  for (int i = 0; i < 500; ++i) {
    // Mostly small forward steps, sometimes a seek, sometimes backwards.
    const int kind = i % 10;
    t = kind == 9   ? anyTime(random)
        : kind == 8 ? std::max(0.0f, t - 0.3f)
                    : std::fmod(t + 0.016f, clip.duration);
    std::vector<engine::BoneTransform> a = engine::ToVector(model->skeleton.BonesBindPose()), b = a;
    playing.Sample(t, a.data(), a.size());
    engine::TrackSampler fresh;
    fresh.Bind(&clip);
    fresh.Sample(t, b.data(), b.size());
    for (size_t bone = 0; bone < a.size(); ++bone) {
      EXPECT_EQ(a[bone].rotation, b[bone].rotation) << "t=" << t;
      EXPECT_EQ(a[bone].translation, b[bone].translation);
    }
  }
}

TEST(AnimationSampler, LinearStepAndCubicValues) {
  auto model = rig::ArmModel();
  std::vector<engine::BoneTransform> pose = engine::ToVector(model->skeleton.BonesBindPose());
  engine::TrackSampler sampler;

  sampler.Bind(&model->skeleton.Animations()[0]);  // bend, linear
  sampler.Sample(0.5f, pose.data(), pose.size());
  EXPECT_NEAR(RotationAngle(pose[1]), rig::kQuarterTurn / 2, 1e-5f);
  sampler.Sample(0.25f, pose.data(), pose.size());
  // Slerp's constant rate: a quarter of the way is a quarter of the turn (a plain nlerp would be
  // 2 atan(0.25 sin45 / (0.75 + 0.25 cos45)), 1.6e-2 rad short).
  EXPECT_NEAR(RotationAngle(pose[1]), rig::kQuarterTurn / 4, 1e-5f);

  sampler.Bind(&model->skeleton.Animations()[1]);  // slide, linear translation
  sampler.Sample(0.5f, pose.data(), pose.size());
  EXPECT_NEAR(pose[0].translation.x, 0.5f, 1e-6f);
  sampler.Sample(5.0f, pose.data(), pose.size());  // past the end holds the last key
  EXPECT_NEAR(pose[0].translation.x, 2.0f, 1e-6f);
  sampler.Sample(-1.0f, pose.data(), pose.size());  // before the start holds the first key
  EXPECT_NEAR(pose[0].translation.x, 0.0f, 1e-6f);

  sampler.Bind(&model->skeleton.Animations()[3]);  // step
  pose.assign(model->skeleton.BonesBindPose().begin(), model->skeleton.BonesBindPose().end());
  sampler.Sample(0.99f, pose.data(), pose.size());
  EXPECT_NEAR(RotationAngle(pose[1]), 0.0f, 1e-3f);
  sampler.Sample(1.0f, pose.data(), pose.size());
  EXPECT_NEAR(RotationAngle(pose[1]), rig::kQuarterTurn, 1e-3f);
  sampler.Sample(1.99f, pose.data(), pose.size());
  EXPECT_NEAR(RotationAngle(pose[1]), rig::kQuarterTurn, 1e-3f);

  // Cubic: keys 0 -> 1 over 2 s with out-tangent 1/s at the first key and 0 at the second. At the
  // middle (s = 0.5): h00 0.5 * 0 + h10 0.125 * 2 s * 1 + h01 0.5 * 1 + h11 (-0.125) * 2 * 0 =
  // 0.75.
  engine::AnimationData cubic;
  engine::AddTrack(cubic, 0, engine::TrackTarget::kTranslation, engine::Interpolation::kCubicSpline,
                   {0.0f, 2.0f},
                   {glm::vec4(0), glm::vec4(0), glm::vec4(1, 0, 0, 0), glm::vec4(0),
                    glm::vec4(1, 0, 0, 0), glm::vec4(0)});
  cubic.duration = 2.0f;
  sampler.Bind(&cubic);
  sampler.Sample(1.0f, pose.data(), pose.size());
  EXPECT_NEAR(pose[0].translation.x, 0.75f, 1e-6f);
  sampler.Sample(2.0f, pose.data(), pose.size());
  EXPECT_NEAR(pose[0].translation.x, 1.0f, 1e-6f);
  sampler.Sample(0.0f, pose.data(), pose.size());
  EXPECT_NEAR(pose[0].translation.x, 0.0f, 1e-6f);
}

TEST(AnimationSampler, CubicRotationStaysUnitLength) {
  auto model = rig::ArmModel();
  engine::AnimationData clip;
  rig::AddBoneKeys(clip, 1, {0.0f, 1.0f},
                   {rig::Bone({0, 2, 0}), rig::Bone({0, 2, 0}, 2.5f, {1, 1, 0})},
                   engine::Interpolation::kCubicSpline);
  rig::SortClip(clip);
  engine::TrackSampler sampler;
  sampler.Bind(&clip);
  std::vector<engine::BoneTransform> pose = engine::ToVector(model->skeleton.BonesBindPose());
  for (float t = 0.0f; t <= 1.0f; t += 0.05f) {
    sampler.Sample(t, pose.data(), pose.size());
    EXPECT_NEAR(glm::length(pose[1].rotation), 1.0f, 1e-5f);
  }
}

TEST(AnimationSampler, ReferenceAndInterpolatingAgreeAtKeyTimes) {
  auto data = rig::ArmModel();
  engine::AnimatedModel reference(nullptr), interpolating(nullptr);
  reference.Load(data);
  interpolating.Load(data);
  reference.SetSampler(engine::SamplerKind::kReference);
  for (int clip = 0; clip < reference.ClipCount(); ++clip) {
    ASSERT_TRUE(reference.Play(clip, false));
    ASSERT_TRUE(interpolating.Play(clip, false));
    for (const engine::Keyframe& key : data->skeleton.Animations()[clip].keyframes) {
      reference.Seek(key.time);
      interpolating.Seek(key.time);
      reference.UpdateAnimation();
      interpolating.UpdateAnimation();
      for (size_t bone = 0; bone < reference.BoneCount(); ++bone) {
        EXPECT_LT(rig::MaxDifference(reference.BonesAnimation()[bone],
                                     interpolating.BonesAnimation()[bone]),
                  1e-5f)
            << "clip " << clip << " t=" << key.time << " bone " << bone;
      }
    }
  }
  // Between keys they differ: the reference holds the last key, the default path interpolates.
  reference.Play("bend");
  interpolating.Play("bend");
  reference.Seek(0.5f);
  interpolating.Seek(0.5f);
  reference.UpdateAnimation();
  interpolating.UpdateAnimation();
  EXPECT_GT(rig::MaxDifference(reference.BonesAbsolute()[2], interpolating.BonesAbsolute()[2]),
            0.1f);
  EXPECT_EQ(reference.CurrentClip(), 0);
}

TEST(AnimationPlayback, LoopingWrapSpeedPauseSeek) {
  engine::AnimatedModel model(nullptr);
  model.Load(rig::ArmModel());
  ASSERT_TRUE(model.Play("bend", true));
  const float expected[] = {0.5f, 1.0f, 1.5f, 0.0f, 0.5f};
  for (float t : expected) {
    model.Update(Step(0.5));
    EXPECT_NEAR(model.CurrentTime(), t, 1e-5f);
  }
  model.Update(Step(4.75));  // 0.5 + 4.75 = 5.25 -> 1.25 after two loops
  EXPECT_NEAR(model.CurrentTime(), 1.25f, 1e-5f);

  model.SetSpeed(2.0f);
  model.Update(Step(0.25));
  EXPECT_NEAR(model.CurrentTime(), 1.75f, 1e-5f);
  model.SetSpeed(-1.0f);  // backwards wraps below zero
  model.Update(Step(2.0));
  EXPECT_NEAR(model.CurrentTime(), 1.75f, 1e-5f);
  model.Update(Step(1.0));
  EXPECT_NEAR(model.CurrentTime(), 0.75f, 1e-5f);
  model.SetSpeed(1.0f);

  model.Pause();
  const glm::mat4 before = model.BoneAbsolute(2);
  model.Update(Step(0.3));
  EXPECT_NEAR(model.CurrentTime(), 0.75f, 1e-6f);
  EXPECT_EQ(rig::MaxDifference(before, model.BoneAbsolute(2)), 0.0f);
  model.Resume();
  model.Update(Step(0.25));
  EXPECT_NEAR(model.CurrentTime(), 1.0f, 1e-5f);
  // At t=1 bend is a full quarter turn: lower sits above upper.
  EXPECT_NEAR(rig::Position(model.BoneAbsolute(2)).y, 4.0f, 1e-5f);

  model.Seek(3.5f);  // looping seek wraps
  EXPECT_NEAR(model.CurrentTime(), 1.5f, 1e-5f);

  ASSERT_TRUE(model.Play("bend", false));
  model.Update(Step(5.0));  // one-shot clamps and holds the end pose
  EXPECT_NEAR(model.CurrentTime(), 2.0f, 1e-6f);
  EXPECT_NEAR(rig::Position(model.BoneAbsolute(2)).x, 1.0f, 1e-5f);
  model.Seek(-1.0f);
  EXPECT_NEAR(model.CurrentTime(), 0.0f, 1e-6f);

  EXPECT_FALSE(model.Play("no such clip"));
  EXPECT_FALSE(model.Play(17));
  EXPECT_EQ(model.CurrentClip(), 0);
}

TEST(AnimationPlayback, PoseIsContinuousAcrossTheLoopSeam) {
  engine::AnimatedModel model(nullptr);
  model.Load(rig::ArmModel());
  ASSERT_TRUE(model.Play("bend", true));
  // The lower joint moves on a unit circle at a quarter turn per second, about (pi/2)/60 per 1/60 s
  // frame; normalised lerp runs up to ~6% faster mid-arc, so allow 10%. A pop at the seam would be
  // a jump of up to the full arc. Check three loops, seams included.
  const double dt = 1.0 / 60.0;
  const float maxStep = rig::kQuarterTurn * static_cast<float>(dt) * 1.10f;
  glm::vec3 previous = rig::Position(model.BoneAbsolute(2));
  int seams = 0;
  float previousTime = model.CurrentTime();
  for (int frame = 0; frame < 360; ++frame) {
    model.Update(Step(dt));
    const glm::vec3 now = rig::Position(model.BoneAbsolute(2));
    EXPECT_LT(glm::length(now - previous), maxStep) << "frame " << frame;
    if (model.CurrentTime() < previousTime) ++seams;
    previousTime = model.CurrentTime();
    previous = now;
  }
  EXPECT_GE(seams, 2);
}

}  // namespace
