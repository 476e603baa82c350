#pragma once
// Track evaluation: the value of one authored track (animation_track.h) between two of its keys.
// This is the one implementation of the interpolation formulas: the runtime's TrackSampler, the
// keyframe list built at load (keyframe_list.h) and the pipeline's key reduction all call it, so
// they give the same values between keys. It sits in content, below animation, so that the
// content readers can build keyframe lists with it.
//
// Linear translation and scale lerp, a + (b - a) t. Linear rotation follows slerp on the shorter
// arc, as glTF defines it, computed as a corrected normalised lerp: the fraction t is first moved
// by a small polynomial in t and in the keys' dot product (SlerpFraction), which makes the
// normalised lerp turn at slerp's constant rate, then the keys are lerped and normalised. That
// costs a dozen multiplies more than a plain nlerp and no trigonometry; the rotation stays within
// 1e-5 rad of slerp for keys up to 170 degrees apart (past that the shorter arc is ill-defined).
// Step holds the key passed. CubicSpline is glTF's Hermite form with the tangents scaled by the
// key interval; rotations are normalised afterwards.
//
// The same rotation rule for whole SIMD registers of keys is rotation_lanes.h's.
//
// Layout: no state; key values are vec4 (translation and scale in xyz, rotations x, y, z, w).

#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

#include "engine/content/animation_data.h"
#include "engine/content/animation_track.h"
#include "engine/content/rotation_lanes.h"

namespace engine {

// The fraction at which the normalised lerp of two unit keys lies where slerp lies at t, for keys
// whose dot product on the shorter arc is `dot` (>= 0): t + v (u - 1/4) K(x, u) with v = t - 1/2,
// u = v^2, x = 1 - dot. Exact at t = 0, 1/2 and 1. Keys longer than unit (dot > 1) get x = 0, the
// plain nlerp.
inline float SlerpFraction(float t, float dot) {
  using namespace slerp_fit;
  const float x0 = 1.0f - dot;
  const float x = x0 > 0.0f ? x0 : 0.0f;
  const float v = t - 0.5f;
  const float u = v * v;
  const float k4 = kX4U0 + u * (kX4U1 + u * (kX4U2 + u * kX4U3));
  const float k3 = kX3U0 + u * (kX3U1 + u * kX3U2);
  const float k2 = kX2U0 + u * kX2U1;
  const float k = x * (kX1U0 + x * (k2 + x * (k3 + x * k4)));
  return t + (v * (u - 0.25f)) * k;
}

// q / |q|, or the identity for a zero q.
inline glm::vec4 NormalizedQuat(const glm::vec4& q) {
  const float length2 = glm::dot(q, q);
  return length2 > 0.0f ? q * (1.0f / std::sqrt(length2)) : glm::vec4(0, 0, 0, 1);
}

// The plain normalised lerp from a to b at fraction s (b already on a's side, for the shorter
// arc); the first key when the blend is zero (zero keys).
inline glm::vec4 NormalizedLerpQuat(const glm::vec4& a, const glm::vec4& b, float s) {
  const glm::vec4 q = a + (b - a) * s;
  const float length2 = glm::dot(q, q);
  return length2 > 0.0f ? q * (1.0f / std::sqrt(length2)) : a;
}

// A Linear rotation track's value a fraction t of the way from key a to key b: slerp on the
// shorter arc, as the corrected nlerp.
inline glm::vec4 BlendRotation(const glm::vec4& a, const glm::vec4& b, float t) {
  const float dot = glm::dot(a, b);
  const bool flip = dot < 0.0f;  // the shorter arc
  const glm::vec4 to = flip ? -b : b;
  return NormalizedLerpQuat(a, to, SlerpFraction(t, flip ? -dot : dot));
}

// A Linear track's value a fraction t of the way from key value a to key value b.
inline glm::vec4 BlendKeys(TrackTarget target, const glm::vec4& a, const glm::vec4& b, float t) {
  return target == TrackTarget::kRotation ? BlendRotation(a, b, t) : a + (b - a) * t;
}

// glTF's cubic Hermite curve from value v0 with out-tangent out0 to value v1 with in-tangent in1,
// at fraction t of an interval of `interval` seconds (the tangents are per second).
inline glm::vec4 Hermite(const glm::vec4& v0, const glm::vec4& out0, const glm::vec4& in1,
                         const glm::vec4& v1, float interval, float t) {
  const float t2 = t * t;
  const float t3 = t2 * t;
  const float h00 = 2.0f * t3 - 3.0f * t2 + 1.0f;
  const float h10 = t3 - 2.0f * t2 + t;
  const float h01 = -2.0f * t3 + 3.0f * t2;
  const float h11 = t3 - t2;
  return h00 * v0 + (h10 * interval) * out0 + h01 * v1 + (h11 * interval) * in1;
}

// The value of `track` (values: its run) between key `key` and key + 1, `interval` seconds apart,
// at fraction t: Step gives key `key`, Linear BlendKeys, CubicSpline Hermite.
inline glm::vec4 EvaluateSegment(const AnimationTrack& track, const glm::vec4* values, uint32_t key,
                                 float interval, float t) {
  switch (track.interpolation) {
    case Interpolation::kStep:
      return values[key];
    case Interpolation::kLinear:
      return BlendKeys(track.target, values[key], values[key + 1], t);
    case Interpolation::kCubicSpline: {
      const glm::vec4 v = Hermite(values[key * 3 + 1], values[key * 3 + 2], values[key * 3 + 3],
                                  values[key * 3 + 4], interval, t);
      return track.target == TrackTarget::kRotation ? NormalizedQuat(v) : v;
    }
  }
  return values[key];
}

// Key `key`'s value of `track` (values: its run; a cubic key's value, not its tangents), held as
// it is; rotations normalised.
inline glm::vec4 HeldKey(const AnimationTrack& track, const glm::vec4* values, uint32_t key) {
  const bool cubic = track.interpolation == Interpolation::kCubicSpline;
  const glm::vec4 v = cubic ? values[key * 3 + 1] : values[key];  // after the in-tangent
  return track.target == TrackTarget::kRotation ? NormalizedQuat(v) : v;
}

// The same for any track of `clip`, decoding a quantised one's key (DecodedHeldKey).
glm::vec4 DecodedHeldKey(const AnimationData& clip, const AnimationTrack& track, uint32_t key);
inline glm::vec4 HeldKey(const AnimationData& clip, const AnimationTrack& track, uint32_t key) {
  return track.Quantised() ? DecodedHeldKey(clip, track, key)
                           : HeldKey(track, clip.Values(track), key);
}

// `track`'s value at `time` in the segment from key `key`: times[key] <= time < times[key + 1].
// At the key's own time, and for Step, the held key; otherwise EvaluateSegment, with the fraction
// computed as TrackSampler computes it. Rotations come back unit. A quantised track's keys are
// decoded as the sampler decodes them.
glm::vec4 SampleSegment(const AnimationData& clip, const AnimationTrack& track, uint32_t key,
                        float time);

// `track`'s value at `time`, searching its keys: before the first key its first value, from the
// last key on its last value, in between SampleSegment; rotations come back unit. `track` is one
// of `clip`'s tracks with its runs in range. For offline and load-time code; the runtime keeps
// cursors instead of searching (TrackSampler).
glm::vec4 SampleTrack(const AnimationData& clip, const AnimationTrack& track, float time);

}  // namespace engine
