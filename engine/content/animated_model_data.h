#pragma once
// AnimatedModelData: a model's skeleton and clips, named after the chapter's class.
//
// Bones are flat arrays in depth-first order: a parent always comes before its children and the
// root bones have parent kNoParent. bonesBindPose is each bone's local transform in the bind pose;
// bonesInverseBindPose is the inverse of the bone's absolute (model-space) bind transform, so that
// palette[i] = bonesAbsolute[i] * bonesInverseBindPose[i] (GLM's column-vector order; the chapter's
// row-vector XNA code writes the same product the other way round).
//
// Bones include the non-joint nodes that sit between or above the skin's joints, so the absolute
// transforms are in the source scene's space. Vertex joint indices are bone indices. bonesIsJoint
// is 1 for the bones that are joints of the source skin(s) and 0 for those extra nodes.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/content/animation_data.h"
#include "engine/content/bone_transform.h"

namespace engine {

constexpr int32_t kNoParent = -1;

struct AnimatedModelData {
  std::vector<std::string> boneNames;
  std::vector<int32_t> bonesParent;
  std::vector<uint8_t> bonesIsJoint;
  std::vector<BoneTransform> bonesBindPose;  // local, TRS
  std::vector<glm::mat4> bonesInverseBindPose;
  std::vector<AnimationData> animations;

  size_t BoneCount() const { return bonesParent.size(); }
};

}  // namespace engine
