#include "engine/content/keyframe_list.h"

#include <algorithm>

#include "engine/content/track_channel.h"
#include "engine/content/track_evaluator.h"

namespace engine {
namespace {

// Appends one bone's keyframes, tracks clip.tracks[first, last), in time order: a merge walk over
// the tracks' key times, each track's cursor moving forward only, so no search and no sort. Every
// distinct time of the tracks gives one keyframe, each channel being SampleTrack's value there.
void AppendBoneKeyframes(const AnimationData& clip, size_t first, size_t last,
                         const BoneTransform& bindPose, std::vector<uint32_t>& next,
                         std::vector<Keyframe>& out) {
  const uint32_t bone = clip.tracks[first].bone;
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
    Keyframe& key = out.emplace_back();
    key.time = time;
    key.bone = bone;
    key.transform = bindPose;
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
        v = HeldKey(track, clip.Values(track), after == 0 ? 0 : after - 1);
      } else {
        v = SampleSegment(clip, track, after - 1, time);
      }
      SetChannel(key.transform, track.target, v);
    }
  }
}

}  // namespace

void BuildKeyframes(AnimationData& clip, const std::vector<BoneTransform>& bindPose) {
  // Each bone's keyframes, bone after bone (a bone's tracks are consecutive, as clips keep them);
  // `groupEnd` marks where each bone's run ends.
  std::vector<Keyframe> byBone;
  size_t trackKeys = 0;
  for (const AnimationTrack& track : clip.tracks) trackKeys += track.keyCount;
  byBone.reserve(trackKeys);
  std::vector<uint32_t> next(clip.tracks.size(), 0);
  std::vector<size_t> groupEnd;
  for (size_t first = 0; first < clip.tracks.size();) {
    size_t last = first + 1;
    while (last < clip.tracks.size() && clip.tracks[last].bone == clip.tracks[first].bone) ++last;
    AppendBoneKeyframes(clip, first, last, bindPose[clip.tracks[first].bone], next, byBone);
    groupEnd.push_back(byBone.size());
    first = last;
  }
  // Order the bones' runs by time; at equal times the earlier bone goes first, as a stable sort of
  // the bone-by-bone list would have it. Each run is sorted, so the distinct times of all of them
  // come from merging the runs in one by one (linear each, and runs share most of their times),
  // and a counting sort on each keyframe's time rank places it without comparisons.
  std::vector<float> all, merged;
  for (size_t g = 0, begin = 0; g < groupEnd.size(); begin = groupEnd[g], ++g) {
    merged.clear();
    size_t i = 0, k = begin;
    while (i < all.size() || k < groupEnd[g]) {
      if (k == groupEnd[g] || (i < all.size() && all[i] < byBone[k].time)) {
        merged.push_back(all[i++]);
      } else {
        if (i < all.size() && all[i] == byBone[k].time) ++i;
        merged.push_back(byBone[k++].time);
      }
    }
    all.swap(merged);
  }
  std::vector<uint32_t> rank(byBone.size()), start(all.size() + 1, 0);
  for (size_t g = 0, begin = 0; g < groupEnd.size(); begin = groupEnd[g], ++g) {
    size_t r = 0;
    for (size_t k = begin; k < groupEnd[g]; ++k) {
      while (all[r] < byBone[k].time) ++r;
      rank[k] = uint32_t(r);
      ++start[r + 1];
    }
  }
  for (size_t r = 0; r < all.size(); ++r) start[r + 1] += start[r];
  clip.keyframes.resize(byBone.size());
  for (size_t k = 0; k < byBone.size(); ++k) clip.keyframes[start[rank[k]]++] = byBone[k];
}

}  // namespace engine
