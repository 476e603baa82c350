#include "engine/content/keyframe_list.h"

#include <algorithm>

#include <glm/gtc/quaternion.hpp>

namespace engine {
namespace {

glm::vec4 Normalized(glm::vec4 q) {
  float length = glm::length(q);
  return length > 0.0f ? q / length : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
}

glm::vec4 Value(const AnimationTrack& track, const glm::vec4* values, size_t key) {
  return values[key * track.ValuesPerKey() + (track.ValuesPerKey() == 3 ? 1 : 0)];
}

// One bone's tracks: clip.tracks[first, last), and its distinct key times, increasing.
struct BoneGroup {
  size_t first, last;
  const float* times;
  size_t timeCount;
};

// The keyframe of `group` at its `index`th time. `cursors` holds, per track, the last key at or
// before the previous time asked of that group; times only grow, so each cursor only moves forward.
Keyframe KeyAt(const AnimationData& clip, const BoneGroup& group,
               const std::vector<BoneTransform>& bindPose, size_t index,
               std::vector<uint32_t>& cursors) {
  const float time = group.times[index];
  Keyframe key;
  key.time = time;
  key.bone = clip.tracks[group.first].bone;
  key.transform = bindPose[key.bone];
  for (size_t t = group.first; t < group.last; ++t) {
    const AnimationTrack& track = clip.tracks[t];
    if (track.keyCount == 0) continue;  // nothing to pose; readers refuse such tracks anyway
    const float* times = clip.Times(track);
    // At one of the track's own key times (the usual case) the value is that key, exactly as
    // SampleTrack gives it, without its search; a track keyed at the group's times is at key
    // `index` without looking.
    uint32_t k = uint32_t(index);
    if (times != group.times || track.keyCount != group.timeCount) {
      uint32_t& cursor = cursors[t];
      while (cursor + 1 < track.keyCount && times[cursor + 1] <= time) ++cursor;
      k = cursor;
    }
    glm::vec4 v;
    // Past either end the track holds its end key, as SampleTrack clamps.
    if (times[k] == time || k + 1 == track.keyCount || time < times[0]) {
      v = Value(track, clip.Values(track), k);
      if (track.target == TrackTarget::kRotation) v = Normalized(v);
    } else {
      v = SampleTrack(clip, track, time);
    }
    switch (track.target) {
      case TrackTarget::kTranslation:
        key.transform.translation = glm::vec3(v);
        break;
      case TrackTarget::kRotation:
        key.transform.rotation = v;
        break;
      case TrackTarget::kScale:
        key.transform.scale = glm::vec3(v);
        break;
    }
  }
  return key;
}

}  // namespace

glm::vec4 SampleTrack(const AnimationData& clip, const AnimationTrack& track, float time) {
  const bool rotation = track.target == TrackTarget::kRotation;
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
  if (track.interpolation == Interpolation::kStep || times[prev] == time)
    return finish(Value(track, values, prev));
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

void BuildKeyframes(AnimationData& clip, const std::vector<BoneTransform>& bindPose) {
  clip.keyframes.clear();
  size_t trackKeys = 0;
  for (const AnimationTrack& track : clip.tracks) trackKeys += track.keyCount;
  std::vector<BoneGroup> groups;
  // Distinct times of the groups whose tracks do not share one run; reserved so that the groups'
  // pointers into it stay valid.
  std::vector<float> merged;
  merged.reserve(trackKeys);
  for (size_t first = 0; first < clip.tracks.size();) {
    const AnimationTrack& lead = clip.tracks[first];
    size_t last = first;
    bool oneRun = true;
    while (last < clip.tracks.size() && clip.tracks[last].bone == lead.bone) {
      oneRun = oneRun && clip.tracks[last].firstTime == lead.firstTime &&
               clip.tracks[last].keyCount == lead.keyCount;
      ++last;
    }
    // The longest run of the group; when it is increasing and holds every key time of the other
    // tracks (the usual case: channels keyed together, or a constant channel collapsed to its
    // first key), it is the group's list of times as it is.
    const AnimationTrack* longest = &lead;
    for (size_t t = first; t < last; ++t)
      if (clip.tracks[t].keyCount > longest->keyCount) longest = &clip.tracks[t];
    const float* run = clip.Times(*longest);
    bool covers = true;
    for (uint32_t k = 1; k < longest->keyCount; ++k) covers = covers && run[k] > run[k - 1];
    for (size_t t = first; t < last && covers && !oneRun; ++t) {
      const float* times = clip.Times(clip.tracks[t]);
      for (uint32_t k = 0; k < clip.tracks[t].keyCount && covers; ++k)
        covers = std::binary_search(run, run + longest->keyCount, times[k]);
    }
    if (covers) {
      groups.push_back({first, last, run, longest->keyCount});
    } else {
      const size_t start = merged.size();
      for (size_t t = first; t < last; ++t) {
        const float* times = clip.Times(clip.tracks[t]);
        merged.insert(merged.end(), times, times + clip.tracks[t].keyCount);
      }
      std::sort(merged.begin() + long(start), merged.end());
      merged.erase(std::unique(merged.begin() + long(start), merged.end()), merged.end());
      groups.push_back({first, last, merged.data() + start, merged.size() - start});
    }
    first = last;
  }
  size_t total = 0;
  for (const BoneGroup& g : groups) total += g.timeCount;
  clip.keyframes.resize(total);
  std::vector<uint32_t> cursors(clip.tracks.size(), 0);
  // Exporters usually key every bone at the same times; then the list comes out in time order
  // directly, without the sort.
  bool sameTimes = !groups.empty();
  for (const BoneGroup& g : groups) {
    sameTimes =
        sameTimes && g.timeCount == groups[0].timeCount &&
        (g.times == groups[0].times || std::equal(g.times, g.times + g.timeCount, groups[0].times));
  }
  Keyframe* out = clip.keyframes.data();
  if (sameTimes) {
    for (size_t k = 0; k < groups[0].timeCount; ++k) {
      for (const BoneGroup& g : groups) *out++ = KeyAt(clip, g, bindPose, k, cursors);
    }
    return;
  }
  // Otherwise walk the union of the groups' times, emitting each group's keyframe at its times,
  // when that is cheap: the same order as sorting, in linear time. The union is built from the
  // distinct runs, which groups usually share; it has at most `total` times.
  std::vector<float> all;
  for (size_t i = 0; i < groups.size(); ++i) {
    bool seen = false;
    for (size_t j = 0; j < i && !seen; ++j)
      seen = groups[j].times == groups[i].times && groups[j].timeCount == groups[i].timeCount;
    if (!seen) all.insert(all.end(), groups[i].times, groups[i].times + groups[i].timeCount);
  }
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  if (uint64_t(all.size()) * groups.size() <= 8 * uint64_t(total) + 4096) {
    std::vector<size_t> next(groups.size(), 0);
    for (float time : all) {
      for (size_t i = 0; i < groups.size(); ++i) {
        const BoneGroup& g = groups[i];
        if (next[i] < g.timeCount && g.times[next[i]] == time) {
          *out++ = KeyAt(clip, g, bindPose, next[i], cursors);
          ++next[i];
        }
      }
    }
    return;
  }
  for (const BoneGroup& g : groups) {
    for (size_t k = 0; k < g.timeCount; ++k) *out++ = KeyAt(clip, g, bindPose, k, cursors);
  }
  std::stable_sort(clip.keyframes.begin(), clip.keyframes.end(),
                   [](const Keyframe& a, const Keyframe& b) { return a.time < b.time; });
}

}  // namespace engine
