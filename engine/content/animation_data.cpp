#include "engine/content/animation_data.h"

namespace engine {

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
