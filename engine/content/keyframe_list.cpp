#include "engine/content/keyframe_list.h"

#include <algorithm>

#include "engine/content/key_quantisation.h"
#include "engine/content/track_channel.h"
#include "engine/content/track_evaluator.h"

namespace engine {
namespace {

// One bone's tracks are clip.tracks[first, last). Both walks below go over their key times in
// order, each track's cursor (`next`, the first key after the time reached) moving forward only, so
// there is no search and no sort.

// Appends the distinct key times of one bone's tracks to `out`, increasing.
void AppendBoneTimes(const AnimationData& clip, size_t first, size_t last,
                     std::vector<uint32_t>& next, std::vector<float>& out) {
  for (size_t t = first; t < last; ++t) next[t] = 0;
  for (;;) {
    float time = 0.0f;
    bool any = false;
    for (size_t t = first; t < last; ++t) {
      const AnimationTrack& track = clip.tracks[t];
      if (next[t] >= track.keyCount) continue;
      const float candidate = clip.Times(track)[next[t]];
      if (!any || candidate < time) time = candidate;
      any = true;
    }
    if (!any) return;
    out.push_back(time);
    for (size_t t = first; t < last; ++t) {
      const AnimationTrack& track = clip.tracks[t];
      const float* times = clip.Times(track);
      while (next[t] < track.keyCount && times[next[t]] <= time) ++next[t];
    }
  }
}

// The bone's pose at `time`, which must not be earlier than the time of the previous call for the
// same cursors: each animated channel is SampleTrack's value there, every other the bind pose's.
BoneTransform PoseAt(const AnimationData& clip, size_t first, size_t last,
                     const BoneTransform& bindPose, std::vector<uint32_t>& next, float time) {
  BoneTransform transform = bindPose;
  for (size_t t = first; t < last; ++t) {
    const AnimationTrack& track = clip.tracks[t];
    if (track.keyCount == 0) continue;  // nothing to pose; readers refuse such tracks anyway
    const float* times = clip.Times(track);
    uint32_t& after = next[t];
    while (after < track.keyCount && times[after] <= time) ++after;
    glm::vec4 v;
    if (after == 0 || after == track.keyCount || times[after - 1] == time) {
      // Before the first key or from the last on the track holds its end key, as SampleTrack
      // clamps; at one of its own key times it is that key.
      v = HeldKey(clip, track, after == 0 ? 0 : after - 1);
    } else {
      v = SampleSegment(clip, track, after - 1, time);
    }
    SetChannel(transform, track.target, v);
  }
  return transform;
}

// The keyframe list of `clip` into `keyframes`; `clip`'s tracks are read, never changed.
void BuildKeyframesOf(const AnimationData& clip, const std::vector<BoneTransform>& bindPose,
                      std::vector<Keyframe>& keyframes) {
  // 1. Each bone's key times, bone after bone (a bone's tracks are consecutive, as clips keep
  //    them); each group holds a bone's tracks and where its run of times ends.
  struct Group {
    size_t firstTrack, lastTrack, timesEnd;
  };
  std::vector<Group> groups;
  std::vector<float> times;
  size_t trackKeys = 0;
  for (const AnimationTrack& track : clip.tracks) trackKeys += track.keyCount;
  times.reserve(trackKeys);
  std::vector<uint32_t> next(clip.tracks.size(), 0);
  for (size_t first = 0; first < clip.tracks.size();) {
    size_t last = first + 1;
    while (last < clip.tracks.size() && clip.tracks[last].bone == clip.tracks[first].bone) ++last;
    AppendBoneTimes(clip, first, last, next, times);
    groups.push_back({first, last, times.size()});
    first = last;
  }
  // 2. Where each keyframe goes: sorted by time, and at equal times the earlier bone first, as a
  //    stable sort of the bone-by-bone list would have it. Each run is sorted, so the distinct
  //    times of all of them come from merging the runs in one by one (linear each, and runs share
  //    most of their times), and a counting sort on each time's rank places it.
  std::vector<float> all, merged;
  for (size_t g = 0, begin = 0; g < groups.size(); begin = groups[g].timesEnd, ++g) {
    merged.clear();
    size_t i = 0, k = begin;
    const size_t end = groups[g].timesEnd;
    while (i < all.size() || k < end) {
      if (k == end || (i < all.size() && all[i] < times[k])) {
        merged.push_back(all[i++]);
      } else {
        if (i < all.size() && all[i] == times[k]) ++i;
        merged.push_back(times[k++]);
      }
    }
    all.swap(merged);
  }
  std::vector<uint32_t> rank(times.size()), start(all.size() + 1, 0);
  for (size_t g = 0, begin = 0; g < groups.size(); begin = groups[g].timesEnd, ++g) {
    size_t r = 0;
    for (size_t k = begin; k < groups[g].timesEnd; ++k) {
      while (all[r] < times[k]) ++r;
      rank[k] = uint32_t(r);
      ++start[r + 1];
    }
  }
  for (size_t r = 0; r < all.size(); ++r) start[r + 1] += start[r];
  // 3. Each bone's keyframes, posed in time order, written straight into place.
  keyframes.resize(times.size());
  for (size_t g = 0, begin = 0; g < groups.size(); begin = groups[g].timesEnd, ++g) {
    const Group& group = groups[g];
    const uint32_t bone = clip.tracks[group.firstTrack].bone;
    for (size_t t = group.firstTrack; t < group.lastTrack; ++t) next[t] = 0;
    for (size_t k = begin; k < group.timesEnd; ++k) {
      Keyframe& key = keyframes[start[rank[k]]++];
      key.time = times[k];
      key.bone = bone;
      key.transform =
          PoseAt(clip, group.firstTrack, group.lastTrack, bindPose[bone], next, times[k]);
    }
  }
}

// `clip` with its quantised tracks' values decoded into floats, for the time of the build: each
// key is decoded once instead of once per keyframe that reads it.
AnimationData DecodedForBuild(const AnimationData& clip) {
  AnimationData decoded;
  decoded.duration = clip.duration;
  decoded.keyTimes = clip.keyTimes;
  decoded.tracks = clip.tracks;
  size_t valueCount = 0;
  for (const AnimationTrack& track : clip.tracks) valueCount += track.ValueCount();
  decoded.keyValues.resize(valueCount);
  size_t first = 0;
  for (AnimationTrack& track : decoded.tracks) {
    glm::vec4* out = decoded.keyValues.data() + first;
    const size_t count = track.ValueCount();
    if (track.Quantised()) {
      const uint16_t* words = clip.Words(track);
      const glm::vec4* ranges = clip.Ranges(track);
      for (size_t v = 0; v < count; ++v) out[v] = DecodeQuantisedValue(track, words, ranges, v);
    } else {
      std::copy_n(clip.Values(track), count, out);
    }
    track.encoding = KeyEncoding::kFloat;
    track.firstValue = uint32_t(first);
    first += count;
  }
  return decoded;
}

}  // namespace

void BuildKeyframes(AnimationData& clip, const std::vector<BoneTransform>& bindPose) {
  bool quantised = false;
  for (const AnimationTrack& track : clip.tracks) quantised = quantised || track.Quantised();
  if (!quantised) {
    BuildKeyframesOf(clip, bindPose, clip.keyframes);
  } else {
    BuildKeyframesOf(DecodedForBuild(clip), bindPose, clip.keyframes);
  }
}

}  // namespace engine
