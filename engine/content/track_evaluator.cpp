#include "engine/content/track_evaluator.h"

#include <algorithm>

namespace engine {

glm::vec4 SampleSegment(const AnimationData& clip, const AnimationTrack& track, uint32_t key,
                        float time) {
  const float* times = clip.Times(track);
  const glm::vec4* values = clip.Values(track);
  if (track.interpolation == Interpolation::kStep || times[key] == time)
    return HeldKey(track, values, key);
  // The same fraction, from the same operations, as TrackSampler's.
  const float interval = times[key + 1] - times[key];
  const float offset = time - times[key];
  const float t = interval > 0.0f ? offset / interval : 0.0f;
  const glm::vec4 v = EvaluateSegment(track, values, key, interval, t);
  // Linear and cubic rotations are unit already, but zero keys blend to the (zero) first key.
  return track.target == TrackTarget::kRotation && glm::dot(v, v) == 0.0f ? NormalizedQuat(v) : v;
}

glm::vec4 SampleTrack(const AnimationData& clip, const AnimationTrack& track, float time) {
  const uint32_t keys = track.keyCount;
  if (keys == 0)
    return track.target == TrackTarget::kRotation ? glm::vec4(0, 0, 0, 1) : glm::vec4(0.0f);
  const float* times = clip.Times(track);
  const glm::vec4* values = clip.Values(track);
  if (time <= times[0]) return HeldKey(track, values, 0);
  if (time >= times[keys - 1]) return HeldKey(track, values, keys - 1);
  // The segment is [key, key + 1]: the last key at or before `time`.
  const uint32_t key = uint32_t(std::upper_bound(times, times + keys, time) - times) - 1;
  return SampleSegment(clip, track, key, time);
}

}  // namespace engine
