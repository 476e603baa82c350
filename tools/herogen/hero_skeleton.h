#pragma once
// HeroSkeleton: the joint hierarchy of the generated character, in depth-first order.
//
// Joints are listed parent before child, with the parent's index (kNoParent for the root) and the
// rest offset from the parent in metres. Every rest rotation is the identity, so a joint's bind
// pose in model space is a pure translation (the sum of offsets up the chain) and clip rotations
// read in the same axes as the model: X to the character's left, Y up, Z forward.

#include <array>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace herogen {

enum Joint : int {
  kHips,
  kSpine,
  kChest,
  kNeck,
  kHead,
  kShoulderL,
  kUpperArmL,
  kLowerArmL,
  kHandL,
  kFingersL,
  kShoulderR,
  kUpperArmR,
  kLowerArmR,
  kHandR,
  kFingersR,
  kUpperLegL,
  kLowerLegL,
  kFootL,
  kToesL,
  kUpperLegR,
  kLowerLegR,
  kFootR,
  kToesR,
  kJointCount
};

constexpr int kNoParent = -1;

struct JointInfo {
  const char* name;
  int parent;
  glm::vec3 rest_offset;  // translation from the parent joint in the bind pose
};

// The table of all joints, indexed by Joint.
const std::array<JointInfo, kJointCount>& Joints();

// Model-space bind position of a joint (rest offsets summed up the chain).
glm::vec3 BindPosition(int joint);

// A pose: one local rotation per joint plus the root's translation (the hips may move).
struct Pose {
  std::array<glm::quat, kJointCount> rotation;
  glm::vec3 hips_translation;
};

// The bind pose: identity rotations, the hips at their rest offset.
Pose BindPose();

// Model-space transforms of every joint for a pose, parents before children.
std::array<glm::mat4, kJointCount> ModelTransforms(const Pose& pose);

}  // namespace herogen
