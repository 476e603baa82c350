#pragma once
// Hand-made skeletons and clips for the animation tests.
//
// The arm rig has three bones in a chain: root at (0,1,0), upper 2 up from the root, lower 1 along
// +X from upper. Its bind-pose absolute positions are therefore (0,1,0), (0,3,0) and (1,3,0). Clips
// are built from per-bone key lists: AddBoneKeys writes a translation, rotation and scale track
// with the given interpolation, and the chapter's keyframe list with the same transforms, so both
// samplers see the same clip.

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/animation/pose.h"
#include "engine/content/model_data.h"

namespace rig {

inline glm::vec4 QuatXyzw(const glm::quat& q) {
  return glm::vec4(q.x, q.y, q.z, q.w);
}

inline engine::BoneTransform Bone(glm::vec3 translation, float angle = 0.0f,
                                  glm::vec3 axis = glm::vec3(0, 0, 1),
                                  glm::vec3 scale = glm::vec3(1.0f)) {
  engine::BoneTransform bone;
  bone.translation = translation;
  bone.rotation = QuatXyzw(glm::angleAxis(angle, glm::normalize(axis)));
  bone.scale = scale;
  return bone;
}

// Appends tracks and keyframes for one bone; call SortClip() after the last bone.
inline void AddBoneKeys(engine::AnimationData& clip, uint32_t bone, const std::vector<float>& times,
                        const std::vector<engine::BoneTransform>& keys,
                        engine::Interpolation interpolation = engine::Interpolation::kLinear) {
  using engine::TrackTarget;
  for (TrackTarget target :
       {TrackTarget::kTranslation, TrackTarget::kRotation, TrackTarget::kScale}) {
    std::vector<glm::vec4> values;
    for (const engine::BoneTransform& key : keys) {
      glm::vec4 value = target == TrackTarget::kTranslation ? glm::vec4(key.translation, 0.0f)
                        : target == TrackTarget::kRotation  ? key.rotation
                                                            : glm::vec4(key.scale, 0.0f);
      if (interpolation == engine::Interpolation::kCubicSpline) {
        values.push_back(glm::vec4(0.0f));  // flat tangents
        values.push_back(value);
        values.push_back(glm::vec4(0.0f));
      } else {
        values.push_back(value);
      }
    }
    engine::AddTrack(clip, bone, target, interpolation, times, values);
  }
  for (size_t k = 0; k < times.size(); ++k) {
    clip.keyframes.push_back({times[k], bone, keys[k]});
  }
  clip.duration = std::max(clip.duration, times.back());
}

inline void SortClip(engine::AnimationData& clip) {
  std::stable_sort(
      clip.keyframes.begin(), clip.keyframes.end(),
      [](const engine::Keyframe& a, const engine::Keyframe& b) { return a.time < b.time; });
  std::stable_sort(clip.tracks.begin(), clip.tracks.end(),
                   [](const engine::AnimationTrack& a, const engine::AnimationTrack& b) {
                     return a.bone != b.bone ? a.bone < b.bone : a.target < b.target;
                   });
}

inline engine::RawAnimatedModel ArmSkeleton() {
  engine::RawAnimatedModel skeleton;
  skeleton.boneNames = {"root", "upper", "lower"};
  skeleton.bonesParent = {engine::kNoParent, 0, 1};
  skeleton.bonesBindPose = {Bone({0, 1, 0}), Bone({0, 2, 0}), Bone({1, 0, 0})};
  const glm::vec3 absolute[3] = {{0, 1, 0}, {0, 3, 0}, {1, 3, 0}};
  for (const glm::vec3& position : absolute) {
    skeleton.bonesInverseBindPose.push_back(glm::translate(glm::mat4(1.0f), -position));
  }
  return skeleton;
}

constexpr float kQuarterTurn = 1.57079632679f;

// Clip 0 "bend": upper turns about Z from 0 to a quarter turn at t=1 and back at t=2 (a seamless
// loop). Clip 1 "slide": the root moves from x=0 to x=2 over 2 s. Clip 2 "wave": lower turns about
// X by a quarter turn and back over 1 s. Clip 3 "step": like bend, but Step-interpolated.
inline std::shared_ptr<engine::ModelData> ArmModel() {
  auto model = std::make_shared<engine::ModelData>();
  engine::RawAnimatedModel skeleton = ArmSkeleton();

  engine::AnimationData bend;
  bend.name = "bend";
  AddBoneKeys(bend, 1, {0.0f, 1.0f, 2.0f},
              {Bone({0, 2, 0}), Bone({0, 2, 0}, kQuarterTurn), Bone({0, 2, 0})});
  SortClip(bend);

  engine::AnimationData slide;
  slide.name = "slide";
  AddBoneKeys(slide, 0, {0.0f, 2.0f}, {Bone({0, 1, 0}), Bone({2, 1, 0})});
  SortClip(slide);

  engine::AnimationData wave;
  wave.name = "wave";
  AddBoneKeys(wave, 2, {0.0f, 0.5f, 1.0f},
              {Bone({1, 0, 0}), Bone({1, 0, 0}, kQuarterTurn, {1, 0, 0}), Bone({1, 0, 0})});
  SortClip(wave);

  engine::AnimationData step;
  step.name = "step";
  AddBoneKeys(step, 1, {0.0f, 1.0f, 2.0f},
              {Bone({0, 2, 0}), Bone({0, 2, 0}, kQuarterTurn), Bone({0, 2, 0})},
              engine::Interpolation::kStep);
  SortClip(step);

  skeleton.animations = {bend, slide, wave, step};
  model->skeleton = engine::AnimatedModelData::Build(std::move(skeleton), "arm");
  return model;
}

inline glm::vec3 Position(const glm::mat4& m) {
  return glm::vec3(m[3]);
}

inline float MaxDifference(const glm::mat4& a, const glm::mat4& b) {
  float worst = 0.0f;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) worst = std::max(worst, std::fabs(a[c][r] - b[c][r]));
  return worst;
}

// A pair of legs: hips at 1 m, each leg thigh (hip joint), a twist bone half-way down the thigh
// (an extra bone between joints), shin (knee, bent a little forward) and foot (ankle at 8 cm),
// plus a spine. The floor is y = 0.
inline std::shared_ptr<engine::ModelData> LegsModel() {
  auto model = std::make_shared<engine::ModelData>();
  engine::RawAnimatedModel s;
  s.boneNames = {"hips",   "spine",   "thigh_l",       "thigh_twist_l", "shin_l",
                 "foot_l", "thigh_r", "thigh_twist_r", "shin_r",        "foot_r"};
  s.bonesParent = {engine::kNoParent, 0, 0, 2, 3, 4, 0, 6, 7, 8};
  s.bonesBindPose = {Bone({0, 1.0f, 0}),       Bone({0, 0.2f, 0}),       Bone({0.1f, -0.05f, 0}),
                     Bone({0, -0.2f, 0.02f}),  Bone({0, -0.25f, 0.03f}), Bone({0, -0.42f, -0.05f}),
                     Bone({-0.1f, -0.05f, 0}), Bone({0, -0.2f, 0.02f}),  Bone({0, -0.25f, 0.03f}),
                     Bone({0, -0.42f, -0.05f})};
  std::vector<glm::mat4> local(s.BoneCount()), absolute(s.BoneCount());
  engine::PoseToMatrices(s.bonesBindPose.data(), nullptr, s.BoneCount(), local.data());
  engine::LocalToAbsolute(s.bonesParent.data(), local.data(), s.BoneCount(), glm::mat4(1.0f),
                          absolute.data());
  for (const glm::mat4& a : absolute) s.bonesInverseBindPose.push_back(glm::inverse(a));
  s.bonesIsJoint.assign(s.BoneCount(), 1);
  model->skeleton = engine::AnimatedModelData::Build(std::move(s), "legs");
  model->boundsMin = glm::vec3(-0.2f, 0.0f, -0.1f);
  model->boundsMax = glm::vec3(0.2f, 1.4f, 0.1f);
  return model;
}

}  // namespace rig
