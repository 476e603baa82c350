#include "engine/content/skeleton_validation.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace engine {

namespace {

std::string ValidateClip(const AnimationData& clip, size_t clipIndex, size_t boneCount) {
  const std::string where = "clip " + std::to_string(clipIndex) + " '" + clip.name + "'";
  if (!std::isfinite(clip.duration) || clip.duration < 0.0f) {
    return where + " has an invalid duration";
  }
  // One track per channel, as glTF requires of a target: the sampler writes some channels as it
  // meets them and blends others in groups, so two tracks of one channel would have no order.
  constexpr size_t kTargets = 3;
  std::vector<int64_t> channelTrack(boneCount * kTargets, -1);
  for (size_t t = 0; t < clip.tracks.size(); ++t) {
    const AnimationTrack& track = clip.tracks[t];
    const std::string trackWhere = where + " track " + std::to_string(t);
    if (track.bone >= boneCount)
      return trackWhere + " names bone " + std::to_string(track.bone) + " of " +
             std::to_string(boneCount);
    if (static_cast<uint8_t>(track.target) > 2) return trackWhere + " has an unknown target";
    int64_t& first = channelTrack[track.bone * kTargets + static_cast<size_t>(track.target)];
    if (first >= 0) {
      static const char* const kNames[kTargets] = {"translation", "rotation", "scale"};
      return trackWhere + " animates bone " + std::to_string(track.bone) + "'s " +
             kNames[static_cast<size_t>(track.target)] + ", as track " + std::to_string(first) +
             " does";
    }
    first = static_cast<int64_t>(t);
    if (static_cast<uint8_t>(track.interpolation) > 2) {
      return trackWhere + " has an unknown interpolation";
    }
    if (!clip.RunsInRange(track)) {
      return trackWhere + " has key runs outside the clip's pools (" +
             std::to_string(track.keyCount) + " keys, " + std::to_string(track.ValueCount()) +
             " values)";
    }
    const float* times = clip.Times(track);
    for (size_t k = 0; k < track.KeyCount(); ++k) {
      if (!std::isfinite(times[k]) || (k > 0 && times[k] < times[k - 1])) {
        return trackWhere + " has unsorted or non-finite key times";
      }
    }
  }
  for (size_t k = 0; k < clip.keyframes.size(); ++k) {
    const Keyframe& key = clip.keyframes[k];
    if (key.bone >= boneCount)
      return where + " keyframe " + std::to_string(k) + " names bone " + std::to_string(key.bone) +
             " of " + std::to_string(boneCount);
    if (!std::isfinite(key.time) || (k > 0 && key.time < clip.keyframes[k - 1].time)) {
      return where + " has unsorted or non-finite keyframe times";
    }
  }
  return {};
}

}  // namespace

std::string ValidateHierarchy(const int32_t* parents, size_t count) {
  for (size_t i = 0; i < count; ++i) {
    const int32_t parent = parents[i];
    if (parent == kNoParent) continue;
    if (parent < 0 || static_cast<size_t>(parent) >= i) {
      return "bone " + std::to_string(i) + " has parent " + std::to_string(parent) +
             ", which does not come before it";
    }
  }
  return {};
}

std::string ValidateSkeleton(const RawAnimatedModel& skeleton) {
  const size_t count = skeleton.BoneCount();
  if (skeleton.bonesBindPose.size() != count || skeleton.bonesInverseBindPose.size() != count ||
      (!skeleton.boneNames.empty() && skeleton.boneNames.size() != count)) {
    return "skeleton arrays disagree on the bone count (" + std::to_string(count) + " parents)";
  }
  std::string error = ValidateHierarchy(skeleton.bonesParent.data(), count);
  if (!error.empty()) return "skeleton: " + error;
  for (size_t c = 0; c < skeleton.animations.size(); ++c) {
    error = ValidateClip(skeleton.animations[c], c, count);
    if (!error.empty()) return error;
  }
  return {};
}

std::string ValidateModel(const ModelData& model) {
  const size_t count = model.skeleton.BoneCount();
  for (size_t v = 0; v < model.vertices.size(); ++v) {
    for (uint16_t joint : model.vertices[v].joints) {
      if (joint >= count) {
        return "vertex " + std::to_string(v) + " names bone " + std::to_string(joint) + " of " +
               std::to_string(count);
      }
    }
  }
  return {};
}

}  // namespace engine
