#include "engine/content/animation_data.h"

#include "engine/content/key_quantisation.h"

namespace engine {

bool AnimationData::RunsInRange(const AnimationTrack& track) const {
  if (uint64_t(track.firstTime) + track.keyCount > keyTimes.size()) return false;
  if (!track.Quantised())
    return uint64_t(track.firstValue) + track.ValueCount() <= keyValues.size();
  return uint64_t(track.firstValue) + uint64_t(track.keyCount) *
                                          QuantisedWordsPerKey(track.target, track.interpolation) <=
             keyWords.size() &&
         uint64_t(track.firstRange) + QuantisedRangeCount(track.interpolation) <= keyRanges.size();
}

glm::vec4 DecodedKeyValue(const AnimationData& clip, const AnimationTrack& track, size_t index) {
  return DecodeQuantisedValue(track, clip.Words(track), clip.Ranges(track), index);
}

std::vector<glm::vec4> TrackValues(const AnimationData& clip, const AnimationTrack& track) {
  std::vector<glm::vec4> values(track.ValueCount());
  for (size_t v = 0; v < values.size(); ++v) values[v] = KeyValue(clip, track, v);
  return values;
}

AnimationTrack& AddTrack(AnimationData& clip, uint32_t bone, TrackTarget target,
                         Interpolation interpolation, const std::vector<float>& times,
                         const std::vector<glm::vec4>& values) {
  AnimationTrack track;
  track.bone = bone;
  track.target = target;
  track.interpolation = interpolation;
  track.firstTime = uint32_t(clip.keyTimes.size());
  track.keyCount = uint32_t(times.size());
  track.firstValue = uint32_t(clip.keyValues.size());
  clip.keyTimes.insert(clip.keyTimes.end(), times.begin(), times.end());
  clip.keyValues.insert(clip.keyValues.end(), values.begin(), values.end());
  clip.tracks.push_back(track);
  return clip.tracks.back();
}

}  // namespace engine
