#pragma once
// Synthetic skinned models built in code, for tests that need exact, known geometry.

#include <vector>

#include <glm/glm.hpp>

#include "engine/content/model_data.h"

namespace testing_support {

// A tube standing on the origin along +y, made of `boneCount` bones in one chain, each `segment`
// metres long. Ring k sits at the joint between bones k-1 and k and is weighted half to each, so
// bending is smooth. One untextured material of the given colour.
engine::ModelData MakeChainTube(int boneCount, float segment, float radius, const glm::vec4& color);

// Local poses that bend every bone of the chain by `bendPerBone` radians about z and twist it by
// `twistPerBone` about y: a long chain curls into a helix.
std::vector<engine::BoneTransform> CurlPose(const engine::ModelData& chain, float bendPerBone,
                                            float twistPerBone);

// Builds `model`'s skeleton again with `clips` appended to its clips (the runtime form is
// read-only, so tests that add clips to a loaded model go through this).
void AppendClips(engine::ModelData& model, std::vector<engine::AnimationData> clips);

// The skinning palette (absolute * inverse bind) of `pose` for `model`'s skeleton; the absolute
// (model-space) matrices too when `absolute` is given.
std::vector<glm::mat4> PaletteFor(const engine::ModelData& model,
                                  const std::vector<engine::BoneTransform>& pose,
                                  std::vector<glm::mat4>* absolute = nullptr);

}  // namespace testing_support
