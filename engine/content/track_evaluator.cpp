#include "engine/content/track_evaluator.h"

#include <algorithm>

#include "engine/content/key_quantisation.h"

namespace engine {

namespace {

// The values a segment from key `key` reads, as floats: a float track's own run, or a quantised
// track's keys `key` and key + 1 decoded into `scratch` (six values for CubicSpline), in which
// case `key` becomes 0.
const glm::vec4* SegmentValues(const AnimationData& clip, const AnimationTrack& track,
                               uint32_t& key, glm::vec4 (&scratch)[6]) {
  if (!track.Quantised()) return clip.Values(track);
  const size_t perKey = track.ValuesPerKey();
  const size_t last = std::min<size_t>(key + 1, track.keyCount - 1);
  size_t used = 0;
  for (size_t k = key; k <= last; ++k)
    for (size_t v = 0; v < perKey; ++v) scratch[used++] = KeyValue(clip, track, k * perKey + v);
  key = 0;
  return scratch;
}

}  // namespace

glm::vec4 DecodedHeldKey(const AnimationData& clip, const AnimationTrack& track, uint32_t key) {
  // Only the held value is decoded: for a cubic key, the one after its in-tangent.
  const size_t perKey = track.ValuesPerKey();
  const glm::vec4 v = DecodedKeyValue(clip, track, key * perKey + (perKey == 3 ? 1 : 0));
  return track.target == TrackTarget::kRotation ? NormalizedQuat(v) : v;
}

glm::vec4 SampleSegment(const AnimationData& clip, const AnimationTrack& track, uint32_t key,
                        float time) {
  const float* times = clip.Times(track);
  if (track.interpolation == Interpolation::kStep || times[key] == time)
    return HeldKey(clip, track, key);
  // The same fraction, from the same operations, as TrackSampler's.
  const float interval = times[key + 1] - times[key];
  const float offset = time - times[key];
  const float t = interval > 0.0f ? offset / interval : 0.0f;
  glm::vec4 scratch[6];
  uint32_t at = key;
  const glm::vec4* values = SegmentValues(clip, track, at, scratch);
  const glm::vec4 v = EvaluateSegment(track, values, at, interval, t);
  // Linear and cubic rotations are unit already, but zero keys blend to the (zero) first key.
  return track.target == TrackTarget::kRotation && glm::dot(v, v) == 0.0f ? NormalizedQuat(v) : v;
}

glm::vec4 SampleTrack(const AnimationData& clip, const AnimationTrack& track, float time) {
  const uint32_t keys = track.keyCount;
  if (keys == 0)
    return track.target == TrackTarget::kRotation ? glm::vec4(0, 0, 0, 1) : glm::vec4(0.0f);
  const float* times = clip.Times(track);
  if (time <= times[0]) return HeldKey(clip, track, 0);
  if (time >= times[keys - 1]) return HeldKey(clip, track, keys - 1);
  // The segment is [key, key + 1]: the last key at or before `time`.
  const uint32_t key = uint32_t(std::upper_bound(times, times + keys, time) - times) - 1;
  return SampleSegment(clip, track, key, time);
}

}  // namespace engine
