#include "engine/animation/bone_attachment.h"

namespace engine {

BoneAttachment AttachToBone(const AnimatedModel& character, const std::string& boneName,
                            const glm::mat4& offset) {
  BoneAttachment attachment;
  attachment.bone = character.BoneIndex(boneName);
  attachment.offset = offset;
  return attachment;
}

BoneAttachment AttachInBindSpace(const AnimatedModel& character, const std::string& boneName) {
  BoneAttachment attachment;
  attachment.bone = character.BoneIndex(boneName);
  if (attachment.bone >= 0 && character.Model()) {
    attachment.offset = character.Model()->skeleton.BonesInverseBindPose()[attachment.bone];
  }
  return attachment;
}

}  // namespace engine
