#pragma once
// AnimatedModelData: a model's skeleton and clips as the runtime reads them, named after the
// chapter's class. It is read-only: only Build() makes one, from a RawAnimatedModel that it
// validates (ValidateSkeleton), so the model reader and the processor are where a model is
// checked, once, and whatever holds an AnimatedModelData may index it without checking again.
//
// Bones are flat arrays in depth-first order: a parent always comes before its children and the
// root bones have parent kNoParent. BonesBindPose() is each bone's local transform in the bind
// pose; BonesInverseBindPose() is the inverse of the bone's absolute (model-space) bind transform,
// so that palette[i] = bonesAbsolute[i] * bonesInverseBindPose[i] (GLM's column-vector order; the
// chapter's row-vector XNA code writes the same product the other way round).
//
// Bones include the non-joint nodes that sit between or above the skin's joints, so the absolute
// transforms are in the source scene's space. Vertex joint indices are bone indices. BonesIsJoint()
// is 1 for the bones that are joints of the source skin(s) and 0 for those extra nodes.
//
// Layout: the RawAnimatedModel it was built from, kept private; the accessors are spans over its
// arrays. ToRaw() copies it back out for offline code that edits a model and builds it again.

#include <string>

#include "engine/content/raw_animated_model.h"
#include "engine/content/span.h"

namespace engine {

class AnimatedModelData {
 public:
  // No bones and no clips: valid, and what a model without a skeleton has until one is built.
  AnimatedModelData() = default;
  // Validates `raw` and takes it over. Throws ContentError "WHO: problem" when the skeleton or one
  // of its clips is inconsistent.
  static AnimatedModelData Build(RawAnimatedModel raw, const std::string& who);

  size_t BoneCount() const { return raw_.bonesParent.size(); }
  // Empty, or one name per bone.
  Span<const std::string> BoneNames() const { return View(raw_.boneNames); }
  Span<const int32_t> BonesParent() const { return View(raw_.bonesParent); }
  Span<const uint8_t> BonesIsJoint() const { return View(raw_.bonesIsJoint); }
  Span<const BoneTransform> BonesBindPose() const { return View(raw_.bonesBindPose); }
  Span<const glm::mat4> BonesInverseBindPose() const { return View(raw_.bonesInverseBindPose); }
  Span<const AnimationData> Animations() const { return View(raw_.animations); }

  RawAnimatedModel ToRaw() const { return raw_; }

 private:
  template <typename T>
  static Span<const T> View(const std::vector<T>& v) {
    return Span<const T>(v.data(), v.size());
  }
  RawAnimatedModel raw_;
};

}  // namespace engine
