#pragma once
// RawAnimatedModel: a skeleton and its clips in editable form, as the importers, the processor and
// tests build them. It is checked by nothing; AnimatedModelData::Build() validates it once and
// turns it into the read-only runtime form that everything downstream of the content takes.
//
// Layout: flat per-bone arrays in depth-first order (a parent before its children, roots with
// parent kNoParent), plus the clips. The fields mean what AnimatedModelData's accessors of the same
// names say (animated_model_data.h).

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/content/animation_data.h"
#include "engine/content/bone_transform.h"

namespace engine {

constexpr int32_t kNoParent = -1;

struct RawAnimatedModel {
  std::vector<std::string> boneNames;
  std::vector<int32_t> bonesParent;
  std::vector<uint8_t> bonesIsJoint;
  std::vector<BoneTransform> bonesBindPose;  // local, TRS
  std::vector<glm::mat4> bonesInverseBindPose;
  std::vector<AnimationData> animations;

  size_t BoneCount() const { return bonesParent.size(); }
};

}  // namespace engine
