#include "engine/animation/ground_speed.h"

#include <algorithm>
#include <vector>

#include "engine/animation/pose.h"
#include "engine/animation/track_sampler.h"

namespace engine {

namespace {

glm::vec3 Horizontal(const glm::vec3& v, const glm::vec3& up) {
  return v - up * glm::dot(v, up);
}

}  // namespace

float RootMotionSpeed(const PoseRig& rig, int clip, int32_t rootBone, const glm::vec3& up) {
  const AnimatedModelData& skeleton = rig.Skeleton();
  if (clip < 0 || static_cast<size_t>(clip) >= skeleton.Animations().size()) return 0.0f;
  const AnimationData& data = skeleton.Animations()[clip];
  if (!(data.duration > 0.0f)) return 0.0f;
  const glm::vec3 upAxis = glm::normalize(up);
  for (const AnimationTrack& track : data.tracks) {
    if (static_cast<int32_t>(track.bone) != rootBone || track.target != TrackTarget::kTranslation ||
        track.KeyCount() < 2) {
      continue;
    }
    const size_t stride = track.ValuesPerKey();
    const size_t offset = stride == 3 ? 1 : 0;
    const glm::vec3 first(KeyValue(data, track, offset));
    const glm::vec3 last(KeyValue(data, track, (track.KeyCount() - 1) * stride + offset));
    return glm::length(Horizontal(last - first, upAxis)) / data.duration;
  }
  return 0.0f;
}

float FootContactSpeed(const PoseRig& rig, int clip, const int32_t* feet, size_t footCount,
                       const glm::vec3& up, int samples) {
  const AnimatedModelData& skeleton = rig.Skeleton();
  if (clip < 0 || static_cast<size_t>(clip) >= skeleton.Animations().size()) return 0.0f;
  const AnimationData& data = skeleton.Animations()[clip];
  const size_t count = skeleton.BoneCount();
  if (!(data.duration > 0.0f) || footCount == 0 || samples < 2) return 0.0f;
  for (size_t f = 0; f < footCount; ++f) {
    if (feet[f] < 0 || static_cast<size_t>(feet[f]) >= count) return 0.0f;
  }
  const glm::vec3 upAxis = glm::normalize(up);
  const float step = data.duration / static_cast<float>(samples);

  TrackSampler sampler;
  sampler.Bind(&data);
  std::vector<BoneTransform> pose(count);
  std::vector<glm::mat4> local(count), absolute(count);
  std::vector<glm::vec3> footPositions((samples + 1) * footCount);
  for (int s = 0; s <= samples; ++s) {
    pose.assign(skeleton.BonesBindPose().begin(), skeleton.BonesBindPose().end());
    sampler.Sample(step * static_cast<float>(s), pose.data(), count);
    PoseToMatrices(pose.data(), nullptr, count, local.data());
    LocalToAbsolute(skeleton.BonesParent().data(), local.data(), count, glm::mat4(1.0f),
                    absolute.data());
    for (size_t f = 0; f < footCount; ++f) {
      footPositions[s * footCount + f] = glm::vec3(absolute[feet[f]][3]);
    }
  }

  std::vector<float> speeds;
  speeds.reserve(samples);
  for (int s = 0; s < samples; ++s) {
    size_t planted = 0;
    for (size_t f = 1; f < footCount; ++f) {
      if (glm::dot(footPositions[s * footCount + f], upAxis) <
          glm::dot(footPositions[s * footCount + planted], upAxis)) {
        planted = f;
      }
    }
    const glm::vec3 moved =
        footPositions[(s + 1) * footCount + planted] - footPositions[s * footCount + planted];
    speeds.push_back(glm::length(Horizontal(moved, upAxis)) / step);
  }
  std::nth_element(speeds.begin(), speeds.begin() + speeds.size() / 2, speeds.end());
  return speeds[speeds.size() / 2];
}

float EstimateGroundSpeed(const PoseRig& rig, int clip, int32_t rootBone, const int32_t* feet,
                          size_t footCount, const glm::vec3& up) {
  const float root = RootMotionSpeed(rig, clip, rootBone, up);
  const float planted = FootContactSpeed(rig, clip, feet, footCount, up);
  return root > 0.01f * planted ? root : planted;
}

}  // namespace engine
