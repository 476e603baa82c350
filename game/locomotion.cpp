#include "game/locomotion.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

#include "engine/animation/ground_speed.h"
#include "engine/animation/pose_blend.h"

namespace walker {
namespace {

constexpr float kGaitFade = 0.25f;  // seconds of cross-fade between gaits
constexpr float kActionFade = 0.15f;
constexpr float kLayerRamp = 0.2f;  // seconds for the upper-body layer to blend in and out

bool NameHas(const std::string& name, const char* part) {
  std::string lower = name;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower.find(part) != std::string::npos;
}

}  // namespace

const char* GaitName(Gait gait) {
  switch (gait) {
    case Gait::kFirstClip:
      return "first clip";
    case Gait::kIdle:
      return "idle";
    case Gait::kWalk:
      return "walk";
    case Gait::kRun:
      return "run";
    case Gait::kAction:
      return "action";
    case Gait::kJump:
      return "jump";
  }
  return "?";
}

int FindUpperBodyBone(const engine::AnimatedModelData& skeleton) {
  for (const char* part : {"chest", "spine", "torso"}) {
    for (size_t i = 0; i < skeleton.BoneNames().size(); ++i) {
      if (NameHas(skeleton.BoneNames()[i], part)) return static_cast<int>(i);
    }
  }
  return -1;
}

std::vector<int32_t> FindFootBones(const engine::AnimatedModelData& skeleton) {
  std::vector<int32_t> feet;
  for (size_t i = 0; i < skeleton.BoneNames().size(); ++i) {
    const std::string& name = skeleton.BoneNames()[i];
    if (NameHas(name, "foot") || NameHas(name, "toe") || NameHas(name, "ankle")) {
      feet.push_back(static_cast<int32_t>(i));
    }
  }
  return feet;
}

float EstimateGroundSpeed(const engine::PoseRig& rig, int clip, float fallback) {
  const engine::AnimatedModelData& skeleton = rig.Skeleton();
  if (clip < 0 || clip >= static_cast<int>(skeleton.Animations().size())) return fallback;
  const std::vector<int32_t> feet = FindFootBones(skeleton);
  if (feet.empty()) return fallback;
  const float speed = engine::FootContactSpeed(rig, clip, feet.data(), feet.size());
  if (!std::isfinite(speed) || speed < 0.1f * fallback || speed > 5.0f * fallback) return fallback;
  return speed;
}

void Locomotion::Bind(engine::AnimatedModel* model, const LocomotionClips& clips, float walkSpeed,
                      float runSpeed, std::vector<float> upperBodyMask) {
  model_ = model;
  clips_ = clips;
  walkSpeed_ = walkSpeed;
  runSpeed_ = runSpeed;
  upperBodyMask_ = std::move(upperBodyMask);
  gait_ = GaitForSpeed(0.0f);
  const int clip = ClipFor(gait_);
  if (clip >= 0) model_->Play(clip, true);
}

Gait Locomotion::GaitForSpeed(float speed) const {
  const bool hasIdle = clips_.idle >= 0, hasWalk = clips_.walk >= 0, hasRun = clips_.run >= 0;
  if (!hasIdle && !hasWalk && !hasRun) return Gait::kFirstClip;
  if (speed < 0.2f * walkSpeed_ && hasIdle) return Gait::kIdle;
  if (hasWalk && (!hasRun || speed < 0.5f * (walkSpeed_ + runSpeed_))) return Gait::kWalk;
  if (hasRun) return Gait::kRun;
  return hasIdle ? Gait::kIdle : Gait::kWalk;
}

int Locomotion::ClipFor(Gait gait) const {
  switch (gait) {
    case Gait::kIdle:
      return clips_.idle;
    case Gait::kWalk:
      return clips_.walk;
    case Gait::kRun:
      return clips_.run;
    case Gait::kAction:
      return actionClip_;
    case Gait::kJump:
      return clips_.jump;
    case Gait::kFirstClip:
      return model_->ClipCount() > 0 ? 0 : -1;
  }
  return -1;
}

void Locomotion::StartWave(float groundSpeed) {
  if (clips_.wave < 0) return;
  const bool moving = groundSpeed > 0.3f * walkSpeed_;
  if (moving && !upperBodyMask_.empty()) {
    if (model_->SetLayer(clips_.wave, upperBodyMask_, 0.0f, false)) layerPlaying_ = true;
    return;
  }
  actionClip_ = clips_.wave;
  model_->CrossFade(clips_.wave, kActionFade, false);
  model_->SetSpeed(1.0f);
  gait_ = Gait::kAction;
}

bool Locomotion::DriveJump(JumpPhase phase, float phaseLength) {
  const engine::AnimationData* clip = model_->ClipData(clips_.jump);
  if (!clip || clip->duration <= 0.0f) return false;
  // The clip's share of each phase, as fractions of its length.
  constexpr float kLaunch = 0.2f, kTouchDown = 0.75f;
  const float from = phase == JumpPhase::kTakeOff    ? 0.0f
                     : phase == JumpPhase::kAirborne ? kLaunch
                                                     : kTouchDown;
  const float to = phase == JumpPhase::kTakeOff    ? kLaunch
                   : phase == JumpPhase::kAirborne ? kTouchDown
                                                   : 1.0f;
  if (gait_ != Gait::kJump) {
    if (layerPlaying_) {
      model_->ClearLayer();
      layerPlaying_ = false;
    }
    model_->CrossFade(clips_.jump, kActionFade, false);
    model_->Seek(from * clip->duration);
    gait_ = Gait::kJump;
  }
  const float now = model_->CurrentTime() / clip->duration;
  const float rate = (to - from) * clip->duration / std::max(phaseLength, 0.05f);
  model_->SetSpeed(now >= to && phase != JumpPhase::kLanding ? 0.0f : rate);
  return true;
}

void Locomotion::Update(float groundSpeed, JumpPhase phase, float phaseLength, bool wavePressed) {
  if (!model_ || model_->ClipCount() == 0) return;
  if (phase != JumpPhase::kNone && DriveJump(phase, phaseLength)) return;
  if (wavePressed && gait_ != Gait::kAction && !layerPlaying_) StartWave(groundSpeed);

  if (layerPlaying_) {
    const engine::AnimationData* clip = model_->ClipData(model_->LayerClip());
    const float t = model_->LayerTime();
    const float duration = clip ? clip->duration : 0.0f;
    if (!clip || t >= duration) {
      model_->ClearLayer();
      layerPlaying_ = false;
    } else {
      const float ramp = std::min(t, duration - t) / kLayerRamp;
      model_->SetLayerWeight(std::clamp(ramp, 0.0f, 1.0f));
    }
  }

  bool forceFade = resume_ || gait_ == Gait::kJump;  // a jump has just ended
  resume_ = false;
  if (gait_ == Gait::kAction) {
    const engine::AnimationData* clip = model_->ClipData(actionClip_);
    // Leave the action as its end approaches, so the fade back overlaps its last moments.
    if (clip && model_->CurrentTime() < clip->duration - kGaitFade) return;
    forceFade = true;
  }

  const Gait wanted = GaitForSpeed(groundSpeed);
  if (wanted != gait_ || forceFade) {
    const int clip = ClipFor(wanted);
    if (clip >= 0 && clip != model_->CurrentClip()) model_->CrossFade(clip, kGaitFade, true);
    gait_ = wanted;
  }
  float rate = 1.0f;
  if (gait_ == Gait::kWalk) rate = std::clamp(groundSpeed / walkSpeed_, 0.5f, 1.6f);
  if (gait_ == Gait::kRun) rate = std::clamp(groundSpeed / runSpeed_, 0.6f, 1.5f);
  model_->SetSpeed(rate);
}

int ActiveClips(const engine::AnimatedModel& model, ClipWeight out[3]) {
  if (model.CurrentClip() < 0) return 0;
  int count = 0;
  const float fade = model.FadeWeight();
  out[count++] = {model.CurrentClip(), fade};
  if (model.Fading() && model.FadeFromClip() >= 0 && fade < 1.0f) {
    out[count++] = {model.FadeFromClip(), 1.0f - fade};
  }
  if (model.LayerClip() >= 0) out[count++] = {model.LayerClip(), model.LayerWeight()};
  return count;
}

}  // namespace walker
