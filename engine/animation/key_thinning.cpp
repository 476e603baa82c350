#include "engine/animation/key_thinning.h"

#include <stdexcept>
#include <vector>

#include "engine/animation/track_sampler.h"
#include "engine/content/track_channel.h"

namespace engine {

AnimationData ThinKeys(const AnimationData& clip, const AnimatedModelData& skeleton, int keys) {
  if (keys < 2) throw std::invalid_argument("key thinning needs at least 2 keys per clip");
  if (clip.tracks.empty() || !(clip.duration > 0.0f)) return clip;
  const size_t bones = skeleton.BoneCount();

  AnimationData thin;
  thin.name = clip.name;
  thin.duration = clip.duration;
  thin.keyTimes.resize(size_t(keys));
  for (int k = 0; k < keys; ++k) thin.keyTimes[k] = clip.duration * float(k) / float(keys - 1);
  thin.keyTimes[keys - 1] = clip.duration;  // exactly, so the loop closes

  // The pose at each new key: the bind pose with every animated channel sampled.
  std::vector<std::vector<BoneTransform>> poses(static_cast<size_t>(keys));
  TrackSampler sampler;
  sampler.Bind(&clip);
  for (int k = 0; k < keys; ++k) {
    poses[k].assign(skeleton.BonesBindPose().begin(), skeleton.BonesBindPose().end());
    poses[k].resize(bones);
    sampler.Sample(thin.keyTimes[k], poses[k].data(), bones);
  }

  std::vector<uint8_t> animated(bones, 0);
  thin.tracks.reserve(clip.tracks.size());
  thin.keyValues.reserve(clip.tracks.size() * size_t(keys));
  for (const AnimationTrack& track : clip.tracks) {
    if (track.bone >= bones) continue;
    animated[track.bone] = 1;
    AnimationTrack out;
    out.bone = track.bone;
    out.target = track.target;
    out.interpolation = Interpolation::kLinear;
    out.firstTime = 0;
    out.keyCount = uint32_t(keys);
    out.firstValue = uint32_t(thin.keyValues.size());
    for (int k = 0; k < keys; ++k) {
      const BoneTransform& pose = poses[k][track.bone];
      thin.keyValues.push_back(ChannelOf(pose, track.target));
    }
    thin.tracks.push_back(out);
  }

  // The chapter's list, time-sorted: the keys in time order, bones in index order within a time.
  for (int k = 0; k < keys; ++k) {
    for (size_t b = 0; b < bones; ++b) {
      if (!animated[b]) continue;
      Keyframe key;
      key.time = thin.keyTimes[k];
      key.bone = uint32_t(b);
      key.transform = poses[k][b];
      thin.keyframes.push_back(key);
    }
  }
  return thin;
}

}  // namespace engine
