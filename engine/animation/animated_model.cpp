#include "engine/animation/animated_model.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "engine/animation/pose.h"
#include "engine/animation/pose_blend.h"
#include "engine/content/content_manager.h"

namespace engine {

AnimatedModel::AnimatedModel(GameHost* game) : GameComponent(game) {}

void AnimatedModel::Load(std::shared_ptr<const ModelData> model) {
  if (!model) throw std::invalid_argument("AnimatedModel::Load: no model");
  rig_ = PoseRig::Build(model->skeleton);
  model_ = std::move(model);
  skeleton_ = &model_->skeleton;
  const size_t count = skeleton_->BoneCount();
  boneIndexByName_.clear();
  for (size_t i = 0; i < skeleton_->BoneNames().size(); ++i) {
    boneIndexByName_.emplace(skeleton_->BoneNames()[i], static_cast<int>(i));
  }
  bones_.assign(count, glm::mat4(1.0f));
  bonesAbsolute_.assign(count, glm::mat4(1.0f));
  bonesAnimation_.assign(count, glm::mat4(1.0f));
  bonesTransform_.assign(count, glm::mat4(1.0f));
  absolute_.assign(count, AffineIdentity());
  palette_.assign(count, AffineIdentity());
  custom_.assign(count, AffineIdentity());
  local_.assign(count, AffineIdentity());
  anyCustomTransform_ = false;
  pose_.assign(skeleton_->BonesBindPose().begin(), skeleton_->BonesBindPose().end());
  scratchPose_ = pose_;
  basePose_ = pose_;
  snapshotPose_ = pose_;
  layerMask_.assign(count, 1.0f);

  // Every sampler's cursors get the capacity of the largest clip, so switching clips later does
  // not allocate either.
  for (TrackSampler* sampler : {&activeSampler_, &fadeSampler_, &layerSampler_}) {
    rig_.Reserve(*sampler);
    sampler->Bind(nullptr);
  }
  active_ = ClipState{};
  fadeFrom_ = ClipState{};
  layer_ = ClipState{};
  fadeElapsed_ = fadeDuration_ = 0.0f;
  fading_ = fadeFromSnapshot_ = false;
  UpdateAnimation();
}

void AnimatedModel::Load(ContentManager& content, const std::string& name) {
  Load(content.Load<ModelData>(name));
}

void AnimatedModel::Load(const std::string& name) {
  if (!GetGame()) throw std::logic_error("AnimatedModel::Load(\"" + name + "\"): no Game");
  Load(GetGame()->Services().Get<ContentManager>(), name);
}

int AnimatedModel::BoneIndex(const std::string& name) const {
  const auto found = boneIndexByName_.find(name);
  return found == boneIndexByName_.end() ? -1 : found->second;
}

int AnimatedModel::ClipIndex(const std::string& name) const {
  if (!skeleton_) return -1;
  for (size_t i = 0; i < skeleton_->Animations().size(); ++i) {
    if (skeleton_->Animations()[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int AnimatedModel::ClipCount() const {
  return skeleton_ ? static_cast<int>(skeleton_->Animations().size()) : 0;
}

const AnimationData* AnimatedModel::ClipData(int clip) const {
  return clip >= 0 && clip < ClipCount() ? &skeleton_->Animations()[clip] : nullptr;
}

bool AnimatedModel::Play(int clip, bool loop) {
  const AnimationData* data = ClipData(clip);
  if (!data) return false;
  active_ = ClipState{};
  active_.clip = clip;
  active_.duration = data->duration;
  active_.loop = loop;
  rig_.BindSampler(activeSampler_, clip);
  fadeFrom_.clip = -1;
  fading_ = fadeFromSnapshot_ = false;
  return true;
}

bool AnimatedModel::Play(const std::string& name, bool loop) {
  return Play(ClipIndex(name), loop);
}

bool AnimatedModel::CrossFade(int clip, float seconds, bool loop) {
  if (!ClipData(clip)) return false;
  if (!active_.Active() || !(seconds > 0.0f) || sampler_ == SamplerKind::kReference) {
    return Play(clip, loop);
  }
  if (fading_) {
    // Mid-fade: fade from the blended pose as it is now, held still.
    std::copy(basePose_.begin(), basePose_.end(), snapshotPose_.begin());
    fadeFromSnapshot_ = true;
    fadeFrom_.clip = -1;
  } else {
    // The outgoing clip keeps playing, with its cursors, while it fades out.
    fadeFrom_ = active_;
    std::swap(fadeSampler_, activeSampler_);
    fadeFromSnapshot_ = false;
  }
  fading_ = true;
  fadeElapsed_ = 0.0f;
  fadeDuration_ = seconds;
  active_ = ClipState{};
  active_.clip = clip;
  active_.duration = ClipData(clip)->duration;
  active_.loop = loop;
  rig_.BindSampler(activeSampler_, clip);
  return true;
}

bool AnimatedModel::CrossFade(const std::string& name, float seconds, bool loop) {
  return CrossFade(ClipIndex(name), seconds, loop);
}

bool AnimatedModel::SetLayer(int clip, const std::vector<float>& mask, float weight, bool loop) {
  const AnimationData* data = ClipData(clip);
  if (!data || (!mask.empty() && mask.size() != BoneCount())) return false;
  if (mask.empty()) {
    layerMask_.assign(BoneCount(), 1.0f);
  } else {
    layerMask_.assign(mask.begin(), mask.end());
  }
  layer_ = ClipState{};
  layer_.clip = clip;
  layer_.duration = data->duration;
  layer_.loop = loop;
  layerWeight_ = weight;
  rig_.BindSampler(layerSampler_, clip);
  return true;
}

void AnimatedModel::Stop() {
  active_.clip = -1;
  fadeFrom_.clip = -1;
  fading_ = fadeFromSnapshot_ = false;
  layer_.clip = -1;
}

float AnimatedModel::FadeWeight() const {
  if (!fading_ || !(fadeDuration_ > 0.0f)) return 1.0f;
  const float weight = fadeElapsed_ / fadeDuration_;
  return weight < 1.0f ? weight : 1.0f;
}

void AnimatedModel::SetBoneTransform(int bone, const glm::mat4& transform) {
  if (bone < 0 || static_cast<size_t>(bone) >= bonesTransform_.size()) return;
  bonesTransform_[bone] = transform;
  custom_[bone] = ToAffine(transform);
  if (transform != glm::mat4(1.0f)) anyCustomTransform_ = true;
}

glm::mat4 AnimatedModel::CustomBoneTransform(int bone) const {
  if (bone < 0 || static_cast<size_t>(bone) >= bonesTransform_.size()) return glm::mat4(1.0f);
  return bonesTransform_[bone];
}

glm::mat4 AnimatedModel::BoneAbsolute(int bone) const {
  if (bone < 0 || static_cast<size_t>(bone) >= absolute_.size()) return glm::mat4(1.0f);
  return ToMat4(absolute_[bone]);
}

const std::vector<glm::mat4>& AnimatedModel::Bones() const {
  if (!bonesFresh_) {
    PoseToMatrices(pose_.data(), anyCustomTransform_ ? bonesTransform_.data() : nullptr,
                   bones_.size(), bones_.data());
    bonesFresh_ = true;
  }
  return bones_;
}

const std::vector<glm::mat4>& AnimatedModel::BonesAbsolute() const {
  if (!bonesAbsoluteFresh_) {
    ToMat4(absolute_.data(), absolute_.size(), bonesAbsolute_.data());
    bonesAbsoluteFresh_ = true;
  }
  return bonesAbsolute_;
}

const std::vector<glm::mat4>& AnimatedModel::BonesAnimation() const {
  if (!bonesAnimationFresh_) {
    ToMat4(palette_.data(), palette_.size(), bonesAnimation_.data());
    bonesAnimationFresh_ = true;
  }
  return bonesAnimation_;
}

void AnimatedModel::Update(const GameTime& time) {
  if (!skeleton_) return;
  if (!paused_) {
    const float step = time.ElapsedSeconds() * speed_;
    active_.Advance(step);
    layer_.Advance(step);
    if (fading_) {
      fadeFrom_.Advance(step);
      fadeElapsed_ += step < 0.0f ? -step : step;
      if (fadeElapsed_ >= fadeDuration_) {
        fading_ = fadeFromSnapshot_ = false;
        fadeFrom_.clip = -1;
      }
    }
  }
  UpdateAnimation();
}

void AnimatedModel::UpdateAnimation() {
  if (!skeleton_) return;
  if (solver_) solver_->BeforePose(*this);
  const size_t count = palette_.size();
  if (sampler_ == SamplerKind::kReference) {
    ReferencePass();
    bonesFresh_ = true;
  } else {
    SampleInterpolated();
    // Only the active clip's own pose matches its rest pose bone for bone.
    const bool clipPoseOnly = active_.Active() && !fading_ && !layer_.Active();
    PoseToPalette(pose_.data(), anyCustomTransform_ ? custom_.data() : nullptr, rig_.Parents(),
                  parentAffine_, rig_.InverseBind(), count, absolute_.data(), palette_.data(),
                  clipPoseOnly ? &rig_.Rest(active_.clip) : nullptr);
    bonesFresh_ = false;
  }
  bonesAbsoluteFresh_ = bonesAnimationFresh_ = false;
  if (solver_) solver_->AfterPose(*this);
}

void AnimatedModel::ReferencePass() {
  const size_t count = palette_.size();
  SampleReference();
  for (size_t i = 0; i < count; ++i) local_[i] = ToAffine(bones_[i]);
  LocalToPalette(local_.data(), rig_.Parents(), parentAffine_, rig_.InverseBind(), count,
                 absolute_.data(), palette_.data());
}

void AnimatedModel::RefreshSubtree(int bone) {
  if (!skeleton_ || bone < 0 || static_cast<size_t>(bone) >= palette_.size()) return;
  if (sampler_ == SamplerKind::kReference) {
    // The reference sampler bakes the custom transforms into its local matrices: sample again.
    ReferencePass();
  } else {
    const int32_t* parents = rig_.Parents();
    const AffineTransform* inverseBind = rig_.InverseBind();
    for (int i = bone; i < rig_.SubtreeEnds()[bone]; ++i) {
      AffineTransform local = ToAffine(pose_[i]);
      if (anyCustomTransform_) Multiply(local, custom_[i], &local);
      Multiply(parents[i] < 0 ? parentAffine_ : absolute_[parents[i]], local, &absolute_[i]);
      Multiply(absolute_[i], inverseBind[i], &palette_[i]);
    }
    bonesFresh_ = false;
  }
  bonesAbsoluteFresh_ = bonesAnimationFresh_ = false;
}

void AnimatedModel::SampleInterpolated() {
  const size_t count = pose_.size();
  SampleClipPose(rig_, active_, activeSampler_, pose_.data());
  if (fading_) {
    const BoneTransform* from = snapshotPose_.data();
    if (!fadeFromSnapshot_) {
      SampleClipPose(rig_, fadeFrom_, fadeSampler_, scratchPose_.data());
      from = scratchPose_.data();
    }
    BlendPoses(from, pose_.data(), nullptr, FadeWeight(), count, pose_.data());
  }
  std::copy(pose_.begin(), pose_.end(), basePose_.begin());
  if (layer_.Active()) {
    SampleClipPose(rig_, layer_, layerSampler_, scratchPose_.data());
    BlendPoses(pose_.data(), scratchPose_.data(), layerMask_.data(), layerWeight_, count,
               pose_.data());
  }
}

void AnimatedModel::SampleReference() {
  const size_t count = bones_.size();
  const glm::mat4* custom = anyCustomTransform_ ? bonesTransform_.data() : nullptr;
  if (active_.Active()) {
    referenceSampler_.Sample(skeleton_->Animations()[active_.clip], active_.time,
                             skeleton_->BonesBindPose().data(), custom, count, bones_.data());
  } else {
    PoseToMatrices(skeleton_->BonesBindPose().data(), custom, count, bones_.data());
  }
}

}  // namespace engine
