// The track evaluator (track_evaluator.h): its linear rotation blend against an exact slerp in
// double precision, scalar and four-wide, for keys up to 170 degrees apart; and the keyframe list
// built at load (BuildKeyframes) and the runtime's TrackSampler giving the same values between
// keys, since both evaluate tracks with it.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "engine/animation/track_sampler.h"
#include "engine/content/keyframe_list.h"
#include "engine/content/rotation_lanes.h"
#include "engine/content/track_channel.h"
#include "engine/content/track_evaluator.h"

namespace {

using engine::Interpolation;
using engine::TrackTarget;

constexpr double kPi = 3.14159265358979323846;
// The bound of the header: radians of rotation between the blend and slerp.
constexpr double kMaxRotationError = 1e-5;

// Quaternions as x, y, z, w, in double.
glm::dvec4 Multiply(const glm::dvec4& p, const glm::dvec4& q) {
  return {
      p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y, p.w * q.y - p.x * q.z + p.y * q.w + p.z * q.x,
      p.w * q.z + p.x * q.y - p.y * q.x + p.z * q.w, p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z};
}

glm::dvec4 Conjugate(const glm::dvec4& q) {
  return {-q.x, -q.y, -q.z, q.w};
}

// Exact slerp on the shorter arc.
glm::dvec4 Slerp(glm::dvec4 a, glm::dvec4 b, double t) {
  double d = glm::dot(a, b);
  if (d < 0.0) b = -b, d = -d;
  const double h = std::acos(std::min(1.0, d));
  if (h < 1e-12) return a;
  return (std::sin((1.0 - t) * h) * a + std::sin(t * h) * b) / std::sin(h);
}

// The rotation angle between two orientations, accurate for small angles.
double RotationBetween(const glm::dvec4& p, const glm::dvec4& q) {
  const glm::dvec4 r = Multiply(Conjugate(glm::normalize(p)), glm::normalize(q));
  return 2.0 * std::atan2(glm::length(glm::dvec3(r)), std::fabs(r.w));
}

struct KeyPair {
  glm::vec4 a, b;
};

// Unit keys `degrees` of rotation apart about a random axis, from a random orientation; b in the
// opposite hemisphere (the same orientation) every other time.
KeyPair RandomKeys(std::mt19937& random, double degrees, bool flip) {
  std::normal_distribution<double> normal;
  const glm::dvec4 a =
      glm::normalize(glm::dvec4(normal(random), normal(random), normal(random), normal(random)));
  const glm::dvec3 axis =
      glm::normalize(glm::dvec3(normal(random), normal(random), normal(random)));
  const double half = degrees * kPi / 360.0;
  const glm::dvec4 turn(axis * std::sin(half), std::cos(half));
  const glm::dvec4 b = Multiply(a, turn) * (flip ? -1.0 : 1.0);
  return {glm::vec4(a), glm::vec4(b)};
}

#ifdef WALKER_ROTATION_LANES_SSE2
// The SSE2 rotation lanes (rotation_lanes.h) on four pairs at four fractions, transposed in and
// out.
void BlendFour(const KeyPair* keys, const float* t, glm::vec4* out) {
  engine::QuatLanesT<engine::Sse2Ops> a = {_mm_loadu_ps(&keys[0].a.x), _mm_loadu_ps(&keys[1].a.x),
                                           _mm_loadu_ps(&keys[2].a.x), _mm_loadu_ps(&keys[3].a.x)};
  engine::QuatLanesT<engine::Sse2Ops> b = {_mm_loadu_ps(&keys[0].b.x), _mm_loadu_ps(&keys[1].b.x),
                                           _mm_loadu_ps(&keys[2].b.x), _mm_loadu_ps(&keys[3].b.x)};
  _MM_TRANSPOSE4_PS(a.x, a.y, a.z, a.w);
  _MM_TRANSPOSE4_PS(b.x, b.y, b.z, b.w);
  engine::QuatLanesT<engine::Sse2Ops> q =
      engine::BlendRotationLanesT<engine::Sse2Ops>(a, b, _mm_loadu_ps(t));
  _MM_TRANSPOSE4_PS(q.x, q.y, q.z, q.w);
  _mm_storeu_ps(&out[0].x, q.x);
  _mm_storeu_ps(&out[1].x, q.y);
  _mm_storeu_ps(&out[2].x, q.z);
  _mm_storeu_ps(&out[3].x, q.w);
}
#endif

TEST(TrackEvaluator, LinearRotationFollowsSlerpUpTo170Degrees) {
  std::mt19937 random(16);
  double worst = 0.0, worstPlain170 = 0.0;
  size_t samples = 0, differing = 0;
  for (int step = 0; step <= 340; ++step) {
    const double degrees = 0.5 * step;  // 0 to 170
    for (int pair = 0; pair < 4; ++pair) {
      KeyPair keys[4];
      for (int i = 0; i < 4; ++i) keys[i] = RandomKeys(random, degrees, (pair + i) % 2 == 1);
      for (int it = 0; it <= 200; it += 4) {
        float t[4];
        for (int i = 0; i < 4; ++i) t[i] = float(it + i) / 203.0f;
        glm::vec4 scalar[4];
        for (int i = 0; i < 4; ++i) {
          scalar[i] = engine::BlendRotation(keys[i].a, keys[i].b, t[i]);
          const double error = RotationBetween(
              glm::dvec4(scalar[i]), Slerp(glm::dvec4(keys[i].a), glm::dvec4(keys[i].b), t[i]));
          worst = std::max(worst, error);
          ASSERT_LE(error, kMaxRotationError) << degrees << " degrees apart, t = " << t[i];
          ++samples;
          if (step == 340) {
            const glm::vec4 to = glm::dot(keys[i].a, keys[i].b) < 0.0f ? -keys[i].b : keys[i].b;
            const glm::vec4 plain = engine::NormalizedLerpQuat(keys[i].a, to, t[i]);
            worstPlain170 = std::max(
                worstPlain170,
                RotationBetween(glm::dvec4(plain),
                                Slerp(glm::dvec4(keys[i].a), glm::dvec4(keys[i].b), t[i])));
          }
        }
#ifdef WALKER_ROTATION_LANES_SSE2
        glm::vec4 lanes[4];
        BlendFour(keys, t, lanes);
        for (int i = 0; i < 4; ++i)
          if (std::memcmp(&lanes[i], &scalar[i], sizeof(glm::vec4)) != 0) ++differing;
#endif
      }
    }
  }
  EXPECT_EQ(differing, 0u) << "four-wide blends differing from the scalar ones, of " << samples;
  // The check can fail: a plain nlerp is far outside the bound at 170 degrees.
  EXPECT_GT(worstPlain170, 100 * kMaxRotationError);
  std::printf(
      "largest rotation error %.3g rad over %zu samples (plain nlerp at 170 degrees: %.3g)\n",
      worst, samples, worstPlain170);
}

TEST(TrackEvaluator, LinearRotationIsExactAtTheEndsAndTheMiddle) {
  std::mt19937 random(3);
  for (double degrees : {10.0, 90.0, 170.0}) {
    const KeyPair keys = RandomKeys(random, degrees, true);
    EXPECT_EQ(engine::SlerpFraction(0.0f, 0.3f), 0.0f);
    EXPECT_EQ(engine::SlerpFraction(0.5f, 0.3f), 0.5f);
    EXPECT_EQ(engine::SlerpFraction(1.0f, 0.3f), 1.0f);
    const glm::vec4 start = engine::BlendRotation(keys.a, keys.b, 0.0f);
    const glm::vec4 end = engine::BlendRotation(keys.a, keys.b, 1.0f);
    EXPECT_LT(RotationBetween(glm::dvec4(start), glm::dvec4(keys.a)), 1e-6);
    EXPECT_LT(RotationBetween(glm::dvec4(end), glm::dvec4(keys.b)), 1e-6);
  }
  // Zero keys give the first key, as the runtime always has.
  EXPECT_EQ(engine::BlendRotation(glm::vec4(0.0f), glm::vec4(0.0f), 0.3f), glm::vec4(0.0f));
}

// A clip of `bones` bones whose tracks are keyed at different times: wide linear rotations, cubic
// and step rotations, and translations keyed between the rotation keys, so the keyframe list
// evaluates tracks between their keys.
engine::AnimationData MixedClip(size_t bones, std::mt19937& random) {
  engine::AnimationData clip;
  clip.name = "mixed";
  clip.duration = 2.0f;
  const std::vector<float> rotationTimes = {0.0f, 0.5f, 1.3f, 2.0f};
  for (size_t bone = 0; bone < bones; ++bone) {
    const Interpolation kind = bone % 5 == 3   ? Interpolation::kStep
                               : bone % 5 == 4 ? Interpolation::kCubicSpline
                                               : Interpolation::kLinear;
    std::vector<glm::vec4> values;
    glm::vec4 previous = RandomKeys(random, 0.0, false).a;
    for (size_t k = 0; k < rotationTimes.size(); ++k) {
      // Each key turns up to 170 degrees from the one before.
      const KeyPair pair = RandomKeys(random, 170.0 * double(k + bone % 3) / 4.0, k % 2 == 1);
      const glm::dvec4 turn =
          Multiply(Conjugate(glm::dvec4(pair.a)), glm::dvec4(pair.b));  // a's frame
      const glm::vec4 q = glm::vec4(Multiply(glm::dvec4(previous), turn));
      if (kind == Interpolation::kCubicSpline) values.push_back(glm::vec4(0.2f, -0.1f, 0.0f, 0.1f));
      values.push_back(q);
      if (kind == Interpolation::kCubicSpline) values.push_back(glm::vec4(-0.1f, 0.3f, 0.1f, 0.0f));
      previous = q;
    }
    engine::AddTrack(clip, uint32_t(bone), TrackTarget::kTranslation, Interpolation::kLinear,
                     {0.0f, 0.2f, 0.7f, 1.1f, 2.0f},
                     {glm::vec4(0.0f), glm::vec4(1, 2, 3, 0), glm::vec4(-1, 0.5f, 2, 0),
                      glm::vec4(float(bone), 1, 0, 0), glm::vec4(0, 0, 1, 0)});
    engine::AddTrack(clip, uint32_t(bone), TrackTarget::kRotation, kind, rotationTimes, values);
    engine::AddTrack(clip, uint32_t(bone), TrackTarget::kScale, Interpolation::kLinear,
                     {0.0f, 0.9f}, {glm::vec4(1, 1, 1, 0), glm::vec4(2, 1, 0.5f, 0)});
  }
  return clip;
}

bool AtOwnKey(const engine::AnimationData& clip, const engine::AnimationTrack& track, float time) {
  const float* times = clip.Times(track);
  return time <= times[0] || time >= times[track.keyCount - 1] ||
         std::find(times, times + track.keyCount, time) != times + track.keyCount;
}

TEST(TrackEvaluator, KeyframeListAndSamplerAgreeBetweenKeys) {
  std::mt19937 random(21);
  const size_t bones = 11;  // 7 linear rotations: a group of four and a remainder of three
  engine::AnimationData clip = MixedClip(bones, random);
  const std::vector<engine::BoneTransform> bindPose(bones);
  engine::BuildKeyframes(clip, bindPose);
  ASSERT_FALSE(clip.keyframes.empty());

  for (bool simd : {false, true}) {
    engine::TrackSampler sampler;
    sampler.Bind(&clip);
    sampler.SetSimd(simd);
    size_t between = 0;
    // Every keyframe of the list against the sampler at the keyframe's time. Where a channel is
    // between its own keys the two compute the same blend: the same bits.
    for (const engine::Keyframe& key : clip.keyframes) {
      std::vector<engine::BoneTransform> pose = bindPose;
      sampler.Sample(key.time, pose.data(), bones);
      for (const engine::AnimationTrack& track : clip.tracks) {
        if (track.bone != key.bone) continue;
        const glm::vec4 listed = engine::ChannelOf(key.transform, track.target);
        const glm::vec4 sampled = engine::ChannelOf(pose[track.bone], track.target);
        if (AtOwnKey(clip, track, key.time) || track.interpolation == Interpolation::kStep) {
          // The list holds the key itself (rotations normalised), the sampler the stored key.
          for (int c = 0; c < 4; ++c) EXPECT_NEAR(listed[c], sampled[c], 1e-6f);
        } else {
          ++between;
          EXPECT_EQ(std::memcmp(&listed, &sampled, sizeof(glm::vec4)), 0)
              << "bone " << track.bone << " target " << int(track.target) << " at " << key.time
              << (simd ? " (SSE2)" : " (scalar)");
        }
      }
    }
    EXPECT_GT(between, 30u);
    // And at times off every key: SampleTrack, the list's evaluation, against the sampler.
    for (int frame = 1; frame < 240; ++frame) {
      const float time = 2.0f * float(frame) / 240.0f + 1e-4f;
      std::vector<engine::BoneTransform> pose = bindPose;
      sampler.Sample(time, pose.data(), bones);
      for (const engine::AnimationTrack& track : clip.tracks) {
        if (AtOwnKey(clip, track, time) || track.interpolation == Interpolation::kStep) continue;
        const glm::vec4 evaluated = engine::SampleTrack(clip, track, time);
        const glm::vec4 sampled = engine::ChannelOf(pose[track.bone], track.target);
        EXPECT_EQ(std::memcmp(&evaluated, &sampled, sizeof(glm::vec4)), 0)
            << "bone " << track.bone << " target " << int(track.target) << " at " << time;
      }
    }
  }
}

}  // namespace
