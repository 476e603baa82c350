#pragma once
// AnimationData: one clip, named after the chapter's class of the same name.
//
// It holds the clip's name and duration, the chapter's flat keyframe list (every bone's full local
// transform at each of its key times, sorted by time; used by the reference sampler), and the
// authored per-channel tracks with their interpolation (used by the default sampler). Tracks are
// sorted by bone, then by target.
//
// Layout: the tracks' keys are pooled per clip. keyTimes holds every run of key times back to
// back and keyValues every float track's values; quantised tracks keep their 16-bit words in
// keyWords and their ranges in keyRanges (key_quantisation.h). A track names its runs by index
// (animation_track.h). Times(track) and Values(track) give a float track's runs, KeyValue() any
// track's value, decoded; AddTrack() appends a float track with its own keys.

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/content/animation_track.h"
#include "engine/content/keyframe.h"

namespace engine {

struct AnimationData {
  std::string name;
  float duration = 0.0f;  // seconds; the last key time of any track
  std::vector<Keyframe> keyframes;
  std::vector<AnimationTrack> tracks;
  std::vector<float> keyTimes;       // pooled key time runs of all tracks
  std::vector<glm::vec4> keyValues;  // pooled key values of the float tracks
  std::vector<uint16_t> keyWords;    // pooled key words of the quantised tracks
  std::vector<glm::vec4> keyRanges;  // pooled ranges of the quantised tracks

  // A track's runs; the track must be one of this clip's and its runs in range (the reader and
  // ValidateSkeleton check that).
  const float* Times(const AnimationTrack& track) const {
    return keyTimes.data() + track.firstTime;
  }
  float* Times(const AnimationTrack& track) { return keyTimes.data() + track.firstTime; }
  const glm::vec4* Values(const AnimationTrack& track) const {
    return keyValues.data() + track.firstValue;
  }
  glm::vec4* Values(const AnimationTrack& track) { return keyValues.data() + track.firstValue; }

  const uint16_t* Words(const AnimationTrack& track) const {
    return keyWords.data() + track.firstValue;
  }
  const glm::vec4* Ranges(const AnimationTrack& track) const {
    return keyRanges.data() + track.firstRange;
  }

  // True when the track's runs lie inside the pools.
  bool RunsInRange(const AnimationTrack& track) const;
};

// Value `index` of the track (0 to ValueCount() - 1, ValuesPerKey() per key), decoded when the
// track is quantised (DecodedKeyValue, for quantised tracks only). For code off the sampling path:
// the sampler keeps decoded keys of its own.
glm::vec4 DecodedKeyValue(const AnimationData& clip, const AnimationTrack& track, size_t index);
inline glm::vec4 KeyValue(const AnimationData& clip, const AnimationTrack& track, size_t index) {
  return track.Quantised() ? DecodedKeyValue(clip, track, index) : clip.Values(track)[index];
}
// All of the track's values, decoded (allocates; for offline code and tests).
std::vector<glm::vec4> TrackValues(const AnimationData& clip, const AnimationTrack& track);

// Appends a track whose keys are `times` (keyCount of them) and `values` (ValuesPerKey() per key),
// copying both into the clip's pools; returns the new track. Offline and test code use it to build
// clips; the reader fills the pools directly.
AnimationTrack& AddTrack(AnimationData& clip, uint32_t bone, TrackTarget target,
                         Interpolation interpolation, const std::vector<float>& times,
                         const std::vector<glm::vec4>& values);

}  // namespace engine
