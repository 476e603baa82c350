#include "engine/animation/track_sampler.h"

#include <algorithm>
#include <cmath>

namespace engine {

namespace {

// How far a cursor walks forward before a binary search is cheaper.
constexpr uint32_t kMaxForwardSteps = 4;

glm::vec4 Hermite(const glm::vec4& v0, const glm::vec4& out0, const glm::vec4& in1,
                  const glm::vec4& v1, float interval, float t) {
  const float t2 = t * t;
  const float t3 = t2 * t;
  const float h00 = 2.0f * t3 - 3.0f * t2 + 1.0f;
  const float h10 = t3 - 2.0f * t2 + t;
  const float h01 = -2.0f * t3 + 3.0f * t2;
  const float h11 = t3 - t2;
  return h00 * v0 + (h10 * interval) * out0 + h01 * v1 + (h11 * interval) * in1;
}

glm::vec4 Normalized(const glm::vec4& q) {
  const float length2 = glm::dot(q, q);
  return length2 > 0.0f ? q * (1.0f / std::sqrt(length2)) : glm::vec4(0, 0, 0, 1);
}

}  // namespace

uint32_t FindKey(const float* times, uint32_t count, float time, uint32_t hint) {
  if (count == 0 || time <= times[0]) return 0;
  if (hint >= count) hint = count - 1;
  if (times[hint] <= time) {
    // Forward playback: a few steps cover every ordinary frame.
    for (uint32_t step = 0; step < kMaxForwardSteps; ++step) {
      if (hint + 1 >= count || time < times[hint + 1]) return hint;
      ++hint;
    }
  }
  // Seek, backwards or wrap: the last key whose time is <= time.
  const float* upper = std::upper_bound(times, times + count, time);
  return static_cast<uint32_t>(upper - times) - 1;
}

void TrackSampler::Bind(const AnimationData* clip) {
  clip_ = clip;
  cursors_.assign(clip ? clip->tracks.size() : 0, 0u);
}

void TrackSampler::Sample(float time, BoneTransform* pose, size_t boneCount) {
  if (clip_ == nullptr) return;
  const std::vector<AnimationTrack>& tracks = clip_->tracks;
  for (size_t i = 0; i < tracks.size(); ++i) {
    const AnimationTrack& track = tracks[i];
    const uint32_t count = track.keyCount;
    if (count == 0 || track.bone >= boneCount) continue;
    const float* times = clip_->Times(track);
    const glm::vec4* values = clip_->Values(track);

    // The common case, inline: time is still inside the cursor's key interval.
    uint32_t key = cursors_[i];
    if (key >= count || time < times[key] || (key + 1 < count && time >= times[key + 1])) {
      key = FindKey(times, count, time, key);
      cursors_[i] = key;
    }

    glm::vec4 value;
    const bool cubic = track.interpolation == Interpolation::kCubicSpline;
    const uint32_t stride = cubic ? 3 : 1;
    const uint32_t valueOffset = cubic ? 1 : 0;  // skip the in-tangent
    if (key + 1 >= count || time <= times[key] || track.interpolation == Interpolation::kStep) {
      value = values[key * stride + valueOffset];
    } else {
      const float interval = times[key + 1] - times[key];
      const float t = interval > 0.0f ? (time - times[key]) / interval : 0.0f;
      if (cubic) {
        value = Hermite(values[key * 3 + 1], values[key * 3 + 2], values[(key + 1) * 3],
                        values[(key + 1) * 3 + 1], interval, t);
        if (track.target == TrackTarget::kRotation) value = Normalized(value);
      } else {
        value = LerpKeys(track.target, values[key], values[key + 1], t);
      }
    }

    BoneTransform& bone = pose[track.bone];
    switch (track.target) {
      case TrackTarget::kTranslation:
        bone.translation = glm::vec3(value);
        break;
      case TrackTarget::kRotation:
        bone.rotation = value;
        break;
      case TrackTarget::kScale:
        bone.scale = glm::vec3(value);
        break;
    }
  }
}

}  // namespace engine
