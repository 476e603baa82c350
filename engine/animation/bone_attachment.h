#pragma once
// BoneAttachment: a static model (a hat, a sword) that follows one bone of an animated character.
//
// The attached model's world matrix is characterWorld * boneAbsolute * offset: the offset places
// the prop in the bone's frame. Props modelled in a socket bone's own frame (the greenman hat,
// sword and shield) use identity; a prop modelled in the character's bind-pose space uses the
// bone's inverse bind pose, so at the bind pose it sits exactly where it was modelled. The bone
// index is resolved once, by name, when the attachment is made; World() is a two-matrix product.

#include <cstdint>
#include <string>

#include <glm/glm.hpp>

#include "engine/animation/animated_model.h"

namespace engine {

struct BoneAttachment {
  int32_t bone = -1;  // -1: not attached; World() then returns characterWorld * offset
  glm::mat4 offset{1.0f};

  glm::mat4 World(const AnimatedModel& character, const glm::mat4& characterWorld) const {
    return characterWorld * character.BoneAbsolute(bone) * offset;
  }
};

// Attaches to the bone called `boneName` (bone -1 when there is none) with an explicit offset.
BoneAttachment AttachToBone(const AnimatedModel& character, const std::string& boneName,
                            const glm::mat4& offset);

// Attaches a prop modelled in the character's bind-pose space: offset = the bone's inverse bind.
BoneAttachment AttachInBindSpace(const AnimatedModel& character, const std::string& boneName);

}  // namespace engine
