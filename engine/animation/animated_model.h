#pragma once
// AnimatedModel: the chapter's component that plays a skinned model's clips, made allocation-free
// and interpolating.
//
// Each Update advances the playing clips by the elapsed game time times the speed, then
// UpdateAnimation() samples the pose and runs one pass over the bones in depth-first order
// (PoseToPalette, pose.h) that yields, as 3x4 affine matrices (affine_transform.h):
//   local          the sampled pose times the custom transform of each bone (not kept);
//   absolute       model-space matrices: absolute[parent] * local, roots under the parent matrix;
//   palette        the skinning palette: absolute * inverse bind pose, in the shaders' row layout.
// The chapter's 4x4 arrays, Bones(), BonesAbsolute() and BonesAnimation(), are built from these on
// demand, at the first call after an update, so an update that nobody reads them after does not
// pay for them; they are not for threads that read one model at once.
// bonesTransform holds a custom matrix per bone (identity by default), applied in the bone's own
// frame on top of the animation: bones[i] = sampled[i] * bonesTransform[i].
// A PoseSolver (pose_solver.h), when one is set, corrects the pose inside the same update: it
// reads the model-space matrices after the pass, writes custom transforms and has the bones it
// changed, and everything below them, carried down again (RefreshSubtree) before the palette is
// read.
//
// Besides the active clip it can cross-fade from the previous clip over a time, and blend one
// layer clip on top through a per-bone mask. The sampler is the interpolating TrackSampler by
// default or the chapter's ReferenceSampler (which ignores fades and layers). Load() sizes every
// buffer; Update() and UpdateAnimation() never allocate. Name look-ups (BoneIndex, ClipIndex) are
// for set-up time, not for every frame.
//
// In the chapter it is a DrawableGameComponent that also draws its model. Here drawing belongs to
// graphics, which sits above animation in the module order, so this is an updating GameComponent
// and the skinning effect draws from its palette (AnimatedModelEffect::StagePalette with
// AffinePalette()), once per frame for every pass.

#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>

#include "engine/animation/affine_transform.h"
#include "engine/animation/clip_state.h"
#include "engine/animation/pose_rig.h"
#include "engine/animation/pose_solver.h"
#include "engine/animation/reference_sampler.h"
#include "engine/animation/track_sampler.h"
#include "engine/content/model_data.h"
#include "engine/core/game_component.h"

namespace engine {

class ContentManager;

enum class SamplerKind { kInterpolating, kReference };

class AnimatedModel : public GameComponent {
 public:
  explicit AnimatedModel(GameHost* game);

  // Takes the model and resets playback to the bind pose. Throws std::invalid_argument naming the
  // problem when the skeleton or its clips are inconsistent.
  void Load(std::shared_ptr<const ModelData> model);
  // The chapter's Load(name): the model through a content manager (cached per name). The first
  // form uses the ContentManager service of the component's Game. Content errors propagate as
  // ContentError naming the file.
  void Load(const std::string& name);
  void Load(ContentManager& content, const std::string& name);
  const ModelData* Model() const { return model_.get(); }
  // The loaded skeleton as posing reads it, validated once by Load().
  const PoseRig& Rig() const { return rig_; }
  size_t BoneCount() const { return bones_.size(); }

  // -1 when there is no such bone or clip.
  int BoneIndex(const std::string& name) const;
  int ClipIndex(const std::string& name) const;
  int ClipCount() const;
  const AnimationData* ClipData(int clip) const;

  // Starts a clip from time 0, ending any fade. False (and nothing changes) for an unknown clip.
  bool Play(int clip, bool loop = true);
  bool Play(const std::string& name, bool loop = true);
  // Starts `clip` from time 0 and fades to it from the current pose over `seconds`. The outgoing
  // clip keeps playing during the fade; when a fade is already running, the new one starts from a
  // snapshot of the pose at that moment, so there is no jump either way.
  bool CrossFade(int clip, float seconds, bool loop = true);
  bool CrossFade(const std::string& name, float seconds, bool loop = true);
  // Plays `clip` on top of the others, each bone weighted by weight * mask[bone] (mask has one
  // entry per bone; see SubtreeMask). An empty mask means every bone.
  bool SetLayer(int clip, const std::vector<float>& mask, float weight = 1.0f, bool loop = true);
  void SetLayerWeight(float weight) { layerWeight_ = weight; }
  void ClearLayer() { layer_.clip = -1; }
  void Stop();

  void SetSpeed(float speed) { speed_ = speed; }
  float Speed() const { return speed_; }
  void Pause() { paused_ = true; }
  void Resume() { paused_ = false; }
  bool Paused() const { return paused_; }
  void SetLooping(bool loop) { active_.loop = loop; }
  bool Looping() const { return active_.loop; }
  void Seek(float time) { active_.Seek(time); }

  int CurrentClip() const { return active_.clip; }
  float CurrentTime() const { return active_.time; }
  // Whether a cross-fade runs, the weight of the new clip (1 when none runs), and the outgoing clip
  // (-1 when none runs, or when the fade starts from a snapshot).
  bool Fading() const { return fading_; }
  float FadeWeight() const;
  int FadeFromClip() const { return fadeFrom_.clip; }
  int LayerClip() const { return layer_.clip; }
  float LayerTime() const { return layer_.time; }
  float LayerWeight() const { return layerWeight_; }

  void SetSampler(SamplerKind kind) { sampler_ = kind; }
  SamplerKind Sampler() const { return sampler_; }

  // The matrix the skeleton's roots hang from (identity by default).
  void SetParent(const glm::mat4& parent) {
    parent_ = parent;
    parentAffine_ = ToAffine(parent);
  }
  const glm::mat4& Parent() const { return parent_; }

  // Custom transform of one bone, applied in the bone's own frame on top of the animation.
  void SetBoneTransform(int bone, const glm::mat4& transform);
  glm::mat4 CustomBoneTransform(int bone) const;

  // The solver run inside every UpdateAnimation (null: none); it must outlive the model or be
  // cleared first.
  void SetPoseSolver(PoseSolver* solver) { solver_ = solver; }
  // Rebuilds the model-space matrices and the palette of `bone` and every bone below it from the
  // last sampled pose and the current custom transforms: a solver's second pass over the chains it
  // changed. Does nothing out of range.
  void RefreshSubtree(int bone);
  // One past the last bone of `bone`'s subtree (bones are depth-first, so a subtree is a range);
  // `bone` itself out of range.
  int SubtreeEnd(int bone) const {
    return bone >= 0 && static_cast<size_t>(bone) < rig_.BoneCount() ? rig_.SubtreeEnds()[bone]
                                                                     : bone;
  }

  // Model-space transform of a bone after the last UpdateAnimation (identity out of range).
  glm::mat4 BoneAbsolute(int bone) const;

  // The 4x4 forms, built on demand (see above).
  const std::vector<glm::mat4>& Bones() const;
  const std::vector<glm::mat4>& BonesAbsolute() const;
  const std::vector<glm::mat4>& BonesAnimation() const;
  const std::vector<glm::mat4>& BonesTransform() const { return bonesTransform_; }
  // What the update computes: model-space matrices and the palette, BoneCount() each.
  const std::vector<AffineTransform>& AffineAbsolute() const { return absolute_; }
  const std::vector<AffineTransform>& AffinePalette() const { return palette_; }

  // Advances time, then calls UpdateAnimation().
  void Update(const GameTime& time) override;
  // Samples the clips at their current times and rebuilds bones, bonesAbsolute, bonesAnimation.
  void UpdateAnimation();

 private:
  void SampleInterpolated();
  void SampleReference();
  // The chapter's path: SampleReference(), then its local matrices down the hierarchy.
  void ReferencePass();

  std::shared_ptr<const ModelData> model_;
  const AnimatedModelData* skeleton_ = nullptr;
  std::unordered_map<std::string, int> boneIndexByName_;

  std::vector<AffineTransform> absolute_;
  std::vector<AffineTransform> palette_;
  PoseRig rig_;                          // the skeleton's parents, inverse bind, subtrees
  std::vector<AffineTransform> custom_;  // bonesTransform_ in 3x4 form
  std::vector<AffineTransform> local_;   // the reference sampler's local matrices
  PoseSolver* solver_ = nullptr;
  std::vector<glm::mat4> bonesTransform_;
  bool anyCustomTransform_ = false;
  glm::mat4 parent_{1.0f};
  AffineTransform parentAffine_ = AffineIdentity();

  // The 4x4 forms and whether each is up to date with the last update. The reference sampler
  // writes the local matrices (bones_) itself.
  mutable std::vector<glm::mat4> bones_;
  mutable std::vector<glm::mat4> bonesAbsolute_;
  mutable std::vector<glm::mat4> bonesAnimation_;
  mutable bool bonesFresh_ = false, bonesAbsoluteFresh_ = false, bonesAnimationFresh_ = false;

  std::vector<BoneTransform> pose_;
  std::vector<BoneTransform> scratchPose_;
  std::vector<BoneTransform> basePose_;      // the last pose before the layer, for snapshots
  std::vector<BoneTransform> snapshotPose_;  // what a fade started during a fade comes from

  ClipState active_;
  ClipState fadeFrom_;
  ClipState layer_;
  TrackSampler activeSampler_;
  TrackSampler fadeSampler_;
  TrackSampler layerSampler_;
  ReferenceSampler referenceSampler_;
  bool fading_ = false;
  bool fadeFromSnapshot_ = false;
  float fadeElapsed_ = 0.0f;
  float fadeDuration_ = 0.0f;
  std::vector<float> layerMask_;
  float layerWeight_ = 1.0f;

  float speed_ = 1.0f;
  bool paused_ = false;
  SamplerKind sampler_ = SamplerKind::kInterpolating;
};

}  // namespace engine
