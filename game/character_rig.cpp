#include "game/character_rig.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/animation/key_thinning.h"
#include "engine/animation/pose_blend.h"
#include "engine/content/palette_limit.h"

namespace walker {
namespace {

// The hero's clips are authored to these ground speeds (metres per second).
constexpr float kHeroWalkSpeed = 1.4f;
constexpr float kHeroRunSpeed = 3.5f;

}  // namespace

void CharacterRig::Load(const Options& options, engine::ContentManager& content,
                        engine::AnimatedModel* animation) {
  ReadModel(options, content);
  const engine::ModelData& data = *model_.data;
  const engine::AnimatedModelData& skeleton = data.skeleton;

  // Characters in other units (centimetres, inches) are brought to a human size.
  const float height = data.boundsMax.y - data.boundsMin.y;
  if (height > 0.0f && (height < 1.0f || height > 2.6f)) scale_ = 1.8f / height;
  lift_ = -data.boundsMin.y * scale_;

  animation_ = animation;
  animation_->Load(model_.data);
  clips_ = ResolveLocomotionClips(skeleton, {options.idleClip, options.walkClip, options.runClip});
  MeasureGroundSpeeds();
  std::printf("%s: %zu bones, %zu clips; walk %.2f m/s, run %.2f m/s\n", Name(),
              skeleton.BoneCount(), skeleton.Animations().size(), tuning_.walkSpeed,
              tuning_.runSpeed);

  posing_ = !options.clipName.empty() || options.poseTime.has_value();
  if (posing_) {
    PoseOnClip(options);
  } else {
    const int upperBody = FindUpperBodyBone(skeleton);
    locomotion_.Bind(
        animation_, clips_, tuning_.walkSpeed, tuning_.runSpeed,
        upperBody >= 0 ? engine::SubtreeMask(skeleton, upperBody) : std::vector<float>());
  }
  FindPelvis();
}

void CharacterRig::ReadModel(const Options& options, engine::ContentManager& content) {
  model_ = LoadCharacterModel(options.modelPath, content, options.modelCache);
  if (!model_.cachePath.empty()) {
    std::printf("%s: %s %s\n", Name(), model_.fromCache ? "loaded the compiled" : "compiled into",
                model_.cachePath.c_str());
  }
  if (options.teachKeys > 0) {
    // For teaching only: the game's own copy gets sparse keys; the content file is untouched.
    auto thinned = std::make_shared<engine::ModelData>(*model_.data);
    engine::RawAnimatedModel skeleton = thinned->skeleton.ToRaw();
    for (engine::AnimationData& clip : skeleton.animations) {
      clip = engine::ThinKeys(clip, thinned->skeleton, options.teachKeys);
    }
    thinned->skeleton = engine::AnimatedModelData::Build(std::move(skeleton), model_.sourceName);
    model_.data = std::move(thinned);
  }
  const engine::AnimatedModelData& skeleton = model_.data->skeleton;
  if (skeleton.BoneCount() > engine::kMaxPaletteBones) {
    throw std::runtime_error(model_.sourceName + ": " + std::to_string(skeleton.BoneCount()) +
                             " bones, more than the palette's " +
                             std::to_string(engine::kMaxPaletteBones));
  }
}

void CharacterRig::MeasureGroundSpeeds() {
  // Ground speeds: the hero's are known; others are measured from the feet, in metres.
  if (model_.isDefaultHero) {
    tuning_.walkSpeed = kHeroWalkSpeed;
    tuning_.runSpeed = kHeroRunSpeed;
    return;
  }
  const engine::PoseRig& rig = animation_->Rig();
  tuning_.walkSpeed = EstimateGroundSpeed(rig, clips_.walk, kHeroWalkSpeed / scale_) * scale_;
  tuning_.runSpeed = EstimateGroundSpeed(rig, clips_.run, kHeroRunSpeed / scale_) * scale_;
  // A run no faster than half again the walk is a failed estimate; assume a usual ratio.
  if (clips_.run < 0 || tuning_.runSpeed < 1.5f * tuning_.walkSpeed) {
    tuning_.runSpeed = tuning_.walkSpeed * (kHeroRunSpeed / kHeroWalkSpeed);
  }
}

void CharacterRig::PoseOnClip(const Options& options) {
  const engine::AnimatedModelData& skeleton = model_.data->skeleton;
  const int clip = options.clipName.empty() ? (clips_.idle >= 0 ? clips_.idle : 0)
                                            : FindClipByName(skeleton, options.clipName);
  if (clip < 0 || clip >= animation_->ClipCount()) {
    std::string list;
    for (const auto& a : skeleton.Animations()) list += (list.empty() ? "" : ", ") + a.name;
    throw std::runtime_error(model_.sourceName + ": no clip named '" + options.clipName +
                             "'; its clips are: " + (list.empty() ? "(none)" : list));
  }
  animation_->Play(clip, true);
  if (options.poseTime) {
    animation_->Seek(static_cast<float>(*options.poseTime));
    animation_->Pause();
  }
  animation_->UpdateAnimation();
}

void CharacterRig::FindPelvis() {
  // The pelvis (or the first bone) carries the blob shadow; its bind-pose height is "standing".
  const engine::AnimatedModelData& skeleton = model_.data->skeleton;
  pelvisBone_ = 0;
  for (const char* name : {"hips", "pelvis", "hip"}) {
    const int bone = animation_->BoneIndex(name);
    if (bone >= 0 && pelvisBone_ == 0) pelvisBone_ = bone;
  }
  if (skeleton.BoneCount() > 0) {
    const glm::mat4 bind = glm::inverse(skeleton.BonesInverseBindPose()[pelvisBone_]);
    pelvisRestHeight_ = (World(glm::vec3(0.0f), 0.0f) * bind[3]).y;
  }
}

void CharacterRig::BindFootIk(const Options& options, const engine::GroundQuery* ground,
                              const glm::mat4& world) {
  const engine::AnimatedModelData& skeleton = model_.data->skeleton;
  engine::LegSet legs;
  if (!options.ikLegs.empty()) {
    try {
      legs = engine::LegsFromNames(skeleton, options.ikLegs);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(model_.sourceName + ": --ik-legs: " + e.what());
    }
  } else {
    legs = engine::FindLegs(skeleton);
  }
  if (!footIk_.Bind(skeleton, legs, model_.data->boundsMin.y)) {
    std::fprintf(stderr,
                 "walker: warning: %s: no legs found by name or shape; playing without foot IK "
                 "(name them with --ik-legs THIGH,SHIN,FOOT;THIGH,SHIN,FOOT)\n",
                 Name());
    return;
  }
  std::printf("%s: foot IK on %s%s\n", Name(), engine::DescribeLegs(skeleton, legs).c_str(),
              options.footIk ? "" : " (off: --no-ik)");
  footIk_.SetGround(ground);
  footIk_.SetEnabled(options.footIk);
  // Full weight from a walk to half-way to the run; none at the run's speed.
  engine::FootIkSettings settings;
  settings.fullSpeed = tuning_.walkSpeed * 1.15f;
  settings.zeroSpeed =
      std::max(settings.fullSpeed + 0.1f, 0.5f * (tuning_.walkSpeed + tuning_.runSpeed) + 0.5f);
  footIk_.SetSettings(settings);
  footIk_.SetWorld(world);
  animation_->SetPoseSolver(&footIk_);
}

void CharacterRig::Browse(int clip) {
  if (posing_ || clip == browsedClip_) return;
  browsedClip_ = clip;
  if (clip >= 0) {
    animation_->ClearLayer();
    animation_->CrossFade(clip, 0.2f, true);
  } else {
    locomotion_.Resume();
  }
}

const char* CharacterRig::ModeName() const {
  if (posing_) return "pose";
  if (browsedClip_ >= 0) return "browse";
  return GaitName(locomotion_.CurrentGait());
}

glm::mat4 CharacterRig::World(const glm::vec3& position, float heading) const {
  glm::mat4 world = glm::translate(glm::mat4(1.0f), position + glm::vec3(0.0f, lift_, 0.0f));
  world = glm::rotate(world, heading, glm::vec3(0.0f, 1.0f, 0.0f));
  return glm::scale(world, glm::vec3(scale_));
}

}  // namespace walker
