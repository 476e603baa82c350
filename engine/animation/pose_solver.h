#pragma once
// PoseSolver: a step that corrects an AnimatedModel's pose inside its update, after the clips
// are sampled and carried to model space and before the palette is final (foot IK is one).
//
// AnimatedModel::UpdateAnimation() calls BeforePose() first, so the solver can take back the
// custom transforms it wrote last time and the pass sees the animation alone; then the one pass
// (local, absolute, palette); then AfterPose(), which reads the model-space matrices, writes custom
// transforms (SetBoneTransform) and carries each changed chain down the hierarchy again
// (RefreshSubtree). Both run every update, so neither may allocate.

namespace engine {

class AnimatedModel;

class PoseSolver {
 public:
  virtual ~PoseSolver() = default;
  virtual void BeforePose(AnimatedModel& model) = 0;
  virtual void AfterPose(AnimatedModel& model) = 0;
};

}  // namespace engine
