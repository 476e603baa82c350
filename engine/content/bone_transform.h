#pragma once
// BoneTransform: a bone's local transform split into translation, rotation and scale (TRS).
//
// Keyframes and poses are kept as TRS rather than matrices so that two poses can be blended or
// interpolated component-wise. Rotation is a unit quaternion stored as (x, y, z, w), the glTF
// order. ToMatrix() composes T * R * S, the glTF node convention.

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace engine {

struct BoneTransform {
  glm::vec3 translation{0.0f};
  glm::vec4 rotation{0.0f, 0.0f, 0.0f, 1.0f};  // quaternion x, y, z, w
  glm::vec3 scale{1.0f};

  glm::quat Quaternion() const { return glm::quat(rotation.w, rotation.x, rotation.y, rotation.z); }

  glm::mat4 ToMatrix() const {
    glm::mat4 m = glm::mat4_cast(Quaternion());
    m[0] *= scale.x;
    m[1] *= scale.y;
    m[2] *= scale.z;
    m[3] = glm::vec4(translation, 1.0f);
    return m;
  }
};

}  // namespace engine
