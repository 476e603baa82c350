#include "hero_skeleton.h"

#include <cmath>

namespace herogen {
namespace {

// Arms hang 8 degrees out from vertical so the hands clear the hips in the bind pose.
constexpr float kArmTilt = 0.1396f;

glm::vec3 ArmSegment(float length, float side) {
  return glm::vec3(side * length * std::sin(kArmTilt), -length * std::cos(kArmTilt), 0.0f);
}

std::array<JointInfo, kJointCount> MakeJoints() {
  std::array<JointInfo, kJointCount> j{};
  j[kHips] = {"hips", kNoParent, {0.0f, 0.98f, 0.0f}};
  j[kSpine] = {"spine", kHips, {0.0f, 0.12f, 0.0f}};
  j[kChest] = {"chest", kSpine, {0.0f, 0.18f, 0.0f}};
  j[kNeck] = {"neck", kChest, {0.0f, 0.22f, 0.0f}};
  j[kHead] = {"head", kNeck, {0.0f, 0.09f, 0.0f}};
  j[kShoulderL] = {"shoulder_l", kChest, {0.04f, 0.17f, 0.0f}};
  j[kUpperArmL] = {"upper_arm_l", kShoulderL, {0.145f, 0.0f, 0.0f}};
  j[kLowerArmL] = {"lower_arm_l", kUpperArmL, ArmSegment(0.29f, 1.0f)};
  j[kHandL] = {"hand_l", kLowerArmL, ArmSegment(0.26f, 1.0f)};
  j[kFingersL] = {"fingers_l", kHandL, ArmSegment(0.095f, 1.0f)};
  j[kShoulderR] = {"shoulder_r", kChest, {-0.04f, 0.17f, 0.0f}};
  j[kUpperArmR] = {"upper_arm_r", kShoulderR, {-0.145f, 0.0f, 0.0f}};
  j[kLowerArmR] = {"lower_arm_r", kUpperArmR, ArmSegment(0.29f, -1.0f)};
  j[kHandR] = {"hand_r", kLowerArmR, ArmSegment(0.26f, -1.0f)};
  j[kFingersR] = {"fingers_r", kHandR, ArmSegment(0.095f, -1.0f)};
  j[kUpperLegL] = {"upper_leg_l", kHips, {0.095f, -0.06f, 0.0f}};
  j[kLowerLegL] = {"lower_leg_l", kUpperLegL, {0.0f, -0.44f, 0.0f}};
  j[kFootL] = {"foot_l", kLowerLegL, {0.0f, -0.40f, 0.0f}};
  j[kToesL] = {"toes_l", kFootL, {0.0f, -0.05f, 0.13f}};
  j[kUpperLegR] = {"upper_leg_r", kHips, {-0.095f, -0.06f, 0.0f}};
  j[kLowerLegR] = {"lower_leg_r", kUpperLegR, {0.0f, -0.44f, 0.0f}};
  j[kFootR] = {"foot_r", kLowerLegR, {0.0f, -0.40f, 0.0f}};
  j[kToesR] = {"toes_r", kFootR, {0.0f, -0.05f, 0.13f}};
  return j;
}

}  // namespace

const std::array<JointInfo, kJointCount>& Joints() {
  static const std::array<JointInfo, kJointCount> joints = MakeJoints();
  return joints;
}

glm::vec3 BindPosition(int joint) {
  glm::vec3 p(0.0f);
  for (int j = joint; j != kNoParent; j = Joints()[j].parent) p += Joints()[j].rest_offset;
  return p;
}

Pose BindPose() {
  Pose pose;
  pose.rotation.fill(glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
  pose.hips_translation = Joints()[kHips].rest_offset;
  return pose;
}

std::array<glm::mat4, kJointCount> ModelTransforms(const Pose& pose) {
  std::array<glm::mat4, kJointCount> model{};
  for (int i = 0; i < kJointCount; ++i) {
    const JointInfo& info = Joints()[i];
    glm::mat4 local = glm::mat4_cast(pose.rotation[i]);
    local[3] = glm::vec4(i == kHips ? pose.hips_translation : info.rest_offset, 1.0f);
    model[i] = info.parent == kNoParent ? local : model[info.parent] * local;
  }
  return model;
}

}  // namespace herogen
