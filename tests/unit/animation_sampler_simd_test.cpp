// The sampler's lane paths (SSE2, four linear blends at once, and AVX2, eight) against its scalar
// path, each forced in turn:
// the same pose bits, on random rotation tracks that include opposite hemispheres, a blend through
// zero-length quaternions, step and cubic tracks mixed in, and a track count that leaves a
// remainder.

#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/animation/track_sampler.h"

namespace {

using engine::Interpolation;
using engine::TrackTarget;

glm::vec4 RandomQuat(std::mt19937& random) {
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  return glm::normalize(glm::vec4(unit(random), unit(random), unit(random), unit(random)));
}

engine::AnimationData RandomClip(size_t bones, std::mt19937& random) {
  engine::AnimationData clip;
  clip.name = "random";
  clip.duration = 2.0f;
  const std::vector<float> times = {0.0f, 0.5f, 1.25f, 2.0f};
  for (size_t bone = 0; bone < bones; ++bone) {
    const Interpolation kind = bone % 7 == 3   ? Interpolation::kStep
                               : bone % 7 == 5 ? Interpolation::kCubicSpline
                                               : Interpolation::kLinear;
    std::vector<glm::vec4> values;
    for (size_t k = 0; k < times.size(); ++k) {
      glm::vec4 q = RandomQuat(random);
      if (bone == 1 && k < 2) q = glm::vec4(0.0f);  // a blend of zeros: the first key is kept
      if (kind == Interpolation::kCubicSpline) values.push_back(glm::vec4(0.1f));
      values.push_back(q);
      if (kind == Interpolation::kCubicSpline) values.push_back(glm::vec4(-0.1f));
    }
    engine::AddTrack(clip, uint32_t(bone), TrackTarget::kTranslation, Interpolation::kLinear,
                     {0.0f, 2.0f}, {glm::vec4(0.0f), glm::vec4(float(bone), 1, 2, 0)});
    engine::AddTrack(clip, uint32_t(bone), TrackTarget::kRotation, kind, times, values);
    if (bone % 2 == 0) {
      engine::AddTrack(clip, uint32_t(bone), TrackTarget::kScale, Interpolation::kLinear,
                       {0.0f, 1.5f}, {glm::vec4(1, 1, 1, 0), glm::vec4(2, 1, 0.5f + bone, 0)});
    }
  }
  return clip;
}

using Path = engine::TrackSampler::Path;

class TrackSamplerPaths : public testing::TestWithParam<Path> {};

TEST_P(TrackSamplerPaths, ForcedPathsGiveTheSameBits) {
  if (!engine::TrackSampler::PathAvailable(GetParam())) {
    GTEST_SKIP() << "this CPU lacks the path";
  }
  std::mt19937 random(5);
  const size_t bones = 39;  // 28 linear rotations: seven groups of four, an odd count for AVX2
  const engine::AnimationData clip = RandomClip(bones, random);
  engine::TrackSampler simd, scalar;
  simd.Bind(&clip);
  scalar.Bind(&clip);
  simd.SetPath(GetParam());
  scalar.SetSimd(false);
  ASSERT_EQ(simd.CurrentPath(), GetParam());
  ASSERT_FALSE(scalar.Simd());
  size_t differing = 0, samples = 0;
  for (int frame = 0; frame <= 150; ++frame) {
    const float time = 0.75f + 0.0173f * float(frame);  // past the end, too
    std::vector<engine::BoneTransform> a(bones), b(bones);
    simd.Sample(time, a.data(), bones);
    scalar.Sample(time, b.data(), bones);
    for (size_t bone = 0; bone < bones; ++bone) {
      ++samples;
      if (std::memcmp(&a[bone].rotation, &b[bone].rotation, sizeof(glm::vec4)) != 0) ++differing;
      EXPECT_EQ(a[bone].translation, b[bone].translation);
      EXPECT_EQ(a[bone].scale, b[bone].scale);
    }
    // Unit quaternions, so the SSE2 normalisation ran.
    EXPECT_NEAR(glm::length(a[2].rotation), 1.0f, 1e-6f);
  }
  EXPECT_EQ(differing, 0u) << "of " << samples;

  // Jumps forward past several keys, back, to the start and past the end: the cursors search.
  for (float time : {0.0f, 1.3f, 0.2f, 1.9f, 2.5f, 0.4f, 0.45f, 1.0f, -0.5f, 0.6f}) {
    std::vector<engine::BoneTransform> a(bones), b(bones);
    simd.Sample(time, a.data(), bones);
    scalar.Sample(time, b.data(), bones);
    EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(engine::BoneTransform) * bones), 0)
        << "at " << time;
  }

  // The zero keys give their first key on both paths.
  std::vector<engine::BoneTransform> a(bones), b(bones);
  simd.Sample(0.25f, a.data(), bones);
  scalar.Sample(0.25f, b.data(), bones);
  EXPECT_EQ(a[1].rotation, glm::vec4(0.0f));
  EXPECT_EQ(b[1].rotation, glm::vec4(0.0f));

  // A remainder: the first 37 bones have 27 linear rotations, three after the groups of four.
  simd.Sample(1.0f, a.data(), bones - 2);
  scalar.Sample(1.0f, b.data(), bones - 2);
  for (size_t bone = 0; bone + 2 < bones; ++bone) {
    EXPECT_EQ(a[bone].rotation, b[bone].rotation);
    EXPECT_EQ(a[bone].translation, b[bone].translation);
    EXPECT_EQ(a[bone].scale, b[bone].scale);
  }
}

INSTANTIATE_TEST_SUITE_P(Lanes, TrackSamplerPaths, testing::Values(Path::kSse2, Path::kAvx2),
                         [](const testing::TestParamInfo<Path>& info) {
                           return info.param == Path::kSse2 ? std::string("Sse2")
                                                            : std::string("Avx2");
                         });

TEST(TrackSamplerPaths, TheBestPathIsTheWidestTheCpuHas) {
  // This project's x86-64 machines all have SSE2; AVX2 is asked of the CPU at run time.
  const Path best = engine::TrackSampler::BestPath();
  if (engine::TrackSampler::PathAvailable(Path::kAvx2)) {
    EXPECT_EQ(best, Path::kAvx2);
  } else if (engine::TrackSampler::PathAvailable(Path::kSse2)) {
    EXPECT_EQ(best, Path::kSse2);
  }
  engine::TrackSampler sampler;
  EXPECT_EQ(sampler.CurrentPath(), best);
  sampler.SetPath(Path::kScalar);
  EXPECT_FALSE(sampler.Simd());
  sampler.SetSimd(true);
  EXPECT_EQ(sampler.CurrentPath(), best);
}

}  // namespace
