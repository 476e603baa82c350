#include "tools/pipeline/track_sampler.h"

#include <algorithm>

#include <glm/gtc/quaternion.hpp>

namespace pipeline {
namespace {

glm::vec4 Normalized(glm::vec4 q) {
  float length = glm::length(q);
  return length > 0.0f ? q / length : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
}

glm::vec4 Value(const engine::AnimationTrack& track, const glm::vec4* values, size_t key) {
  return values[key * track.ValuesPerKey() + (track.ValuesPerKey() == 3 ? 1 : 0)];
}

}  // namespace

glm::vec4 SampleTrack(const engine::AnimationData& clip, const engine::AnimationTrack& track,
                      float time) {
  using engine::Interpolation;
  const bool rotation = track.target == engine::TrackTarget::kRotation;
  const size_t keys = track.KeyCount();
  auto finish = [&](glm::vec4 v) { return rotation ? Normalized(v) : v; };
  if (keys == 0) return rotation ? glm::vec4(0, 0, 0, 1) : glm::vec4(0.0f);
  const float* times = clip.Times(track);
  const glm::vec4* values = clip.Values(track);
  if (time <= times[0]) return finish(Value(track, values, 0));
  if (time >= times[keys - 1]) return finish(Value(track, values, keys - 1));
  // The first key after `time`; the segment is [next - 1, next].
  size_t next = size_t(std::upper_bound(times, times + keys, time) - times);
  size_t prev = next - 1;
  if (track.interpolation == Interpolation::kStep) return finish(Value(track, values, prev));
  const float t0 = times[prev];
  const float dt = times[next] - t0;
  const float u = dt > 0.0f ? (time - t0) / dt : 0.0f;
  const glm::vec4 a = Value(track, values, prev);
  const glm::vec4 b = Value(track, values, next);
  if (track.interpolation == Interpolation::kLinear) {
    if (!rotation) return glm::mix(a, b, u);
    glm::quat qa(a.w, a.x, a.y, a.z), qb(b.w, b.x, b.y, b.z);
    glm::quat q = glm::slerp(qa, qb, u);
    return Normalized(glm::vec4(q.x, q.y, q.z, q.w));
  }
  const glm::vec4 outTangent = values[prev * 3 + 2];
  const glm::vec4 inTangent = values[next * 3 + 0];
  const float u2 = u * u, u3 = u2 * u;
  glm::vec4 v = (2 * u3 - 3 * u2 + 1) * a + (u3 - 2 * u2 + u) * dt * outTangent +
                (-2 * u3 + 3 * u2) * b + (u3 - u2) * dt * inTangent;
  return finish(v);
}

}  // namespace pipeline
