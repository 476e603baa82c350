#include "engine/animation/clip_rest_pose.h"

#include "engine/animation/track_sampler.h"
#include "engine/content/track_channel.h"

namespace engine {

ClipRestPose ClipRestPose::Build(const AnimationData& clip, const BoneTransform* bindPose,
                                 size_t boneCount) {
  ClipRestPose rest;
  rest.pose.assign(bindPose, bindPose + boneCount);
  rest.sampled.assign(boneCount, 0);

  // The held values are taken from the sampler itself, so they are its bits: a one-key track
  // gives the same value at any time.
  std::vector<BoneTransform> sampledAtStart = rest.pose;
  TrackSampler sampler;
  sampler.Bind(&clip);
  sampler.Sample(0.0f, sampledAtStart.data(), boneCount);

  for (uint32_t i = 0; i < clip.tracks.size(); ++i) {
    const AnimationTrack& track = clip.tracks[i];
    if (track.bone >= boneCount || track.keyCount == 0) continue;
    if (track.keyCount > 1) {
      rest.sampledTracks.push_back(i);
      rest.sampled[track.bone] = 1;
    } else {
      SetChannel(rest.pose[track.bone], track.target,
                 ChannelOf(sampledAtStart[track.bone], track.target));
    }
  }
  rest.local.resize(boneCount);
  for (size_t i = 0; i < boneCount; ++i) rest.local[i] = ToAffine(rest.pose[i]);
  return rest;
}

}  // namespace engine
