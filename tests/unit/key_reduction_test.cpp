// Key reduction (tools/pipeline/key_reduction.h): what each interpolation keeps, that the error
// of a chain is carried down it, and, over every clip of the shared test models, that every joint
// stays within the tolerance of the unreduced pose at 30 samples per second.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "engine/animation/animated_model.h"
#include "engine/animation/pose.h"
#include "support/synthetic_models.h"
#include "tools/pipeline/key_reduction.h"
#include "tools/pipeline/pipeline.h"

namespace {

using engine::Interpolation;
using engine::TrackTarget;

glm::vec4 TurnZ(float angle) {
  return glm::vec4(0.0f, 0.0f, std::sin(0.5f * angle), std::cos(0.5f * angle));
}

// A chain of `bones` bones one unit apart along x, no vertices, with inverse binds to match.
engine::ModelData Chain(size_t bones) {
  engine::ModelData model;
  engine::RawAnimatedModel s;
  for (size_t i = 0; i < bones; ++i) {
    s.boneNames.push_back("b" + std::to_string(i));
    s.bonesParent.push_back(i == 0 ? engine::kNoParent : int32_t(i - 1));
    engine::BoneTransform bind;
    bind.translation = glm::vec3(i == 0 ? 0.0f : 1.0f, 0.0f, 0.0f);
    s.bonesBindPose.push_back(bind);
    s.bonesInverseBindPose.push_back(
        glm::translate(glm::mat4(1.0f), glm::vec3(-float(i), 0.0f, 0.0f)));
    s.bonesIsJoint.push_back(1);
  }
  model.skeleton = engine::AnimatedModelData::Build(std::move(s), "chain");
  return model;
}

std::vector<glm::vec3> JointPositions(const engine::ModelData& model,
                                      const engine::AnimationData& clip, float time) {
  const engine::AnimatedModelData& s = model.skeleton;
  std::vector<engine::BoneTransform> pose = engine::ToVector(s.BonesBindPose());
  engine::TrackSampler sampler;
  sampler.Bind(&clip);
  sampler.Sample(time, pose.data(), pose.size());
  std::vector<glm::mat4> local(pose.size()), absolute(pose.size());
  engine::PoseToMatrices(pose.data(), nullptr, pose.size(), local.data());
  engine::LocalToAbsolute(s.BonesParent().data(), local.data(), pose.size(), glm::mat4(1.0f),
                          absolute.data());
  std::vector<glm::vec3> positions;
  for (const glm::mat4& m : absolute) positions.emplace_back(m[3]);
  return positions;
}

TEST(KeyReduction, EachInterpolationKeepsWhatItNeeds) {
  engine::ModelData model = Chain(2);
  engine::AnimationData clip;
  clip.name = "mixed";
  clip.duration = 4.0f;
  const std::vector<float> times = {0, 1, 2, 3, 4};
  // Linear, on a straight line: only the ends are needed.
  engine::AddTrack(clip, 0, TrackTarget::kTranslation, Interpolation::kLinear, times,
                   {glm::vec4(0, 0, 0, 0), glm::vec4(1, 0, 0, 0), glm::vec4(2, 0, 0, 0),
                    glm::vec4(3, 0, 0, 0), glm::vec4(4, 0, 0, 0)});
  // Linear, with a corner at t = 2 far beyond the tolerance: it stays.
  engine::AddTrack(clip, 1, TrackTarget::kTranslation, Interpolation::kLinear, times,
                   {glm::vec4(1, 0, 0, 0), glm::vec4(1, 1, 0, 0), glm::vec4(1, 2, 0, 0),
                    glm::vec4(1, 1, 0, 0), glm::vec4(1, 0, 0, 0)});
  // Step: the keys where the held value changes.
  engine::AddTrack(clip, 1, TrackTarget::kRotation, Interpolation::kStep, times,
                   {TurnZ(0), TurnZ(0), TurnZ(1), TurnZ(1), TurnZ(0)});
  // Cubic spline: every key (in-tangent, value, out-tangent per key).
  std::vector<glm::vec4> cubic;
  for (float t : times) {
    cubic.push_back(glm::vec4(0));
    cubic.push_back(glm::vec4(1.0f + 0.1f * t, 1, 1, 0));
    cubic.push_back(glm::vec4(0));
  }
  engine::AddTrack(clip, 1, TrackTarget::kScale, Interpolation::kCubicSpline, times, cubic);
  testing_support::AppendClips(model, {clip});

  const pipeline::KeyReductionCounts counts = pipeline::ReduceKeys(model, 1e-4f);
  EXPECT_EQ(counts.keysBefore, 20u);
  const engine::AnimationData& thin = model.skeleton.Animations()[0];
  ASSERT_EQ(thin.tracks.size(), 4u);
  auto timesOf = [&](size_t track) {
    const engine::AnimationTrack& t = thin.tracks[track];
    return std::vector<float>(thin.Times(t), thin.Times(t) + t.keyCount);
  };
  EXPECT_EQ(timesOf(0), (std::vector<float>{0, 4}));
  EXPECT_EQ(timesOf(1), (std::vector<float>{0, 2, 4}));
  EXPECT_EQ(timesOf(2), (std::vector<float>{0, 2, 4}));
  EXPECT_EQ(timesOf(3), times);
  EXPECT_EQ(counts.keysAfter, 2u + 3u + 3u + 5u);
  EXPECT_EQ(thin.duration, 4.0f);
  EXPECT_FALSE(thin.keyframes.empty());  // the chapter's list is rebuilt from the kept keys

  // Tolerance 0 keeps every key.
  engine::ModelData untouched = Chain(2);
  testing_support::AppendClips(untouched, {clip});
  const pipeline::KeyReductionCounts none = pipeline::ReduceKeys(untouched, 0.0f);
  EXPECT_EQ(none.keysAfter, none.keysBefore);
  EXPECT_EQ(untouched.skeleton.Animations()[0].keyValues, clip.keyValues);
}

// Ten bones each bend by an amount that, alone, moves the chain's end by half the tolerance. Judged
// one track at a time every bend would go; together they move the end by 4.5 tolerances, so the
// reduction has to see the chain.
TEST(KeyReduction, TheErrorOfAChainIsCarriedDownIt) {
  const size_t bones = 10;
  const float tolerance = 1e-3f;
  engine::ModelData model = Chain(bones);
  const std::vector<float> reach = pipeline::BoneReach(model);
  EXPECT_NEAR(reach[0], 9.0f, 1e-5f);  // the chain's end
  EXPECT_NEAR(reach[8], 1.0f, 1e-5f);
  EXPECT_NEAR(reach[9], 0.1f * pipeline::ModelSize(model), 1e-5f);  // a leaf's least reach

  engine::AnimationData clip;
  clip.name = "bend";
  clip.duration = 2.0f;
  float alone = 0.0f;  // how far every bend together moves the end
  for (size_t b = 0; b + 1 < bones; ++b) {
    const float lever = float(bones - 1 - b);
    const float angle = 0.5f * tolerance / lever;
    alone += angle * lever;
    engine::AddTrack(clip, uint32_t(b), TrackTarget::kRotation, Interpolation::kLinear, {0, 1, 2},
                     {TurnZ(0), TurnZ(angle), TurnZ(0)});
  }
  ASSERT_GT(alone, 4.0f * tolerance);
  testing_support::AppendClips(model, {clip});
  const engine::ModelData original = model;

  const pipeline::KeyReductionCounts counts = pipeline::ReduceKeys(model, tolerance);
  EXPECT_EQ(counts.keysBefore, 27u);
  for (float time : {0.5f, 1.0f, 1.5f}) {
    const std::vector<glm::vec3> expected =
        JointPositions(original, original.skeleton.Animations()[0], time);
    const std::vector<glm::vec3> actual =
        JointPositions(model, model.skeleton.Animations()[0], time);
    for (size_t b = 0; b < bones; ++b) {
      EXPECT_LE(glm::length(expected[b] - actual[b]), tolerance) << "bone " << b << " t " << time;
    }
  }
}

// Every clip of every shared model, reduced with the default tolerance, against the same model
// compiled with every key: each joint's model-space position at 30 samples per second.
TEST(KeyReduction, EverySharedClipStaysWithinTheTolerance) {
  const std::filesystem::path folder(WALKER_SHARED_ASSETS);
  if (!std::filesystem::exists(folder)) {
    GTEST_SKIP() << "shared test models not found at " << WALKER_SHARED_ASSETS;
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() == ".glb" || entry.path().extension() == ".gltf")
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty());
  size_t clipsChecked = 0, allBefore = 0, allAfter = 0;
  for (const std::filesystem::path& file : files) {
    pipeline::CompileOptions everyKey;
    everyKey.keyTolerance = 0.0f;
    auto full = std::make_shared<engine::ModelData>(
        pipeline::CompileModel(file.string(), nullptr, everyKey));
    auto reduced = std::make_shared<engine::ModelData>(pipeline::CompileModel(file.string()));
    const float tolerance = pipeline::kDefaultKeyTolerance * pipeline::ModelSize(*full);
    engine::AnimatedModel a(nullptr), b(nullptr);
    a.Load(full);
    b.Load(reduced);
    ASSERT_EQ(a.ClipCount(), b.ClipCount()) << file;
    size_t before = 0, after = 0;
    for (int clip = 0; clip < a.ClipCount(); ++clip) {
      for (const auto& t : a.ClipData(clip)->tracks) before += t.keyCount;
      for (const auto& t : b.ClipData(clip)->tracks) after += t.keyCount;
      ASSERT_TRUE(a.Play(clip, false) && b.Play(clip, false));
      const float duration = a.ClipData(clip)->duration;
      EXPECT_EQ(b.ClipData(clip)->duration, duration);
      float worst = 0.0f;
      for (int k = 0;; ++k) {
        const float time = std::min(duration, k / 30.0f);
        a.Seek(time);
        b.Seek(time);
        a.UpdateAnimation();
        b.UpdateAnimation();
        for (size_t bone = 0; bone < a.BoneCount(); ++bone) {
          const float error = glm::length(glm::vec3(a.BonesAbsolute()[bone][3]) -
                                          glm::vec3(b.BonesAbsolute()[bone][3]));
          worst = std::max(worst, error);
          EXPECT_LE(error, tolerance) << file.filename() << " clip " << a.ClipData(clip)->name
                                      << " bone " << bone << " t " << time;
        }
        if (time >= duration) break;
      }
      ++clipsChecked;
      std::printf("%s %s: worst joint error %.3g of tolerance %.3g\n",
                  file.filename().string().c_str(), a.ClipData(clip)->name.c_str(), worst,
                  tolerance);
    }
    EXPECT_LE(after, before) << file;
    std::printf("%s: %zu track keys, %zu after reduction\n", file.filename().string().c_str(),
                before, after);
    allBefore += before;
    allAfter += after;
  }
  EXPECT_GT(clipsChecked, 0u);
  EXPECT_LT(allAfter * 2, allBefore) << "the reduction should drop most keys of the shared clips";
}

}  // namespace
