#pragma once
// PoseReport: a model's pose at chosen times of one clip, as the runtime computes it, for tools
// (contentc pose) and tests that compare the runtime with other evaluators.
//
// For each time it holds every bone's model-space matrix (identity parent, so model space is the
// source scene's space, non-joint ancestors included) and every vertex position skinned on the CPU
// with the same palette the shader gets, in ModelData's vertex order (the source file's order when
// compiled with VertexOrder::kSource, as `contentc pose` compiles a source).
// Times outside the clip clamp to its ends, like glTF's own sampling. WritePoseReportJson prints
//   {"clip": NAME, "duration": D, "poses": [{"time": T, "joints": {NAME: [16 floats, column-major],
//    ...}, "vertices": [[x, y, z], ...]}, ...]}
// with only the skin's joints in "joints" (the skeleton's bonesIsJoint flags).

#include <cstdio>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/content/model_data.h"

namespace inspect {

struct PoseFrame {
  float time = 0.0f;
  std::vector<glm::mat4> absolute;   // per bone
  std::vector<glm::vec3> positions;  // per vertex
};

// Throws std::invalid_argument when the model is inconsistent or the clip index is out of range.
std::vector<PoseFrame> ComputePoseReport(const engine::ModelData& model, int clip,
                                         const std::vector<float>& times);

// `isJoint` (one flag per bone) selects the bones listed; when null the skeleton's BonesIsJoint()
// is used. Flags of the wrong size, or none set (a model without a skin), list every bone.
void WritePoseReportJson(std::FILE* out, const engine::ModelData& model, int clip,
                         const std::vector<PoseFrame>& frames,
                         const std::vector<uint8_t>* isJoint = nullptr);

}  // namespace inspect
