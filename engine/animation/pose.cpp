#include "engine/animation/pose.h"

#include "engine/content/animated_model_data.h"

namespace engine {

void LocalToAbsolute(const int32_t* parents, const glm::mat4* local, size_t count,
                     const glm::mat4& parentMatrix, glm::mat4* absolute) {
  for (size_t i = 0; i < count; ++i) {
    const int32_t parent = parents[i];
    const glm::mat4& base = parent < 0 ? parentMatrix : absolute[parent];
    absolute[i] = base * local[i];
  }
}

void ComputePalette(const glm::mat4* absolute, const glm::mat4* inverseBind, size_t count,
                    glm::mat4* palette) {
  for (size_t i = 0; i < count; ++i) palette[i] = absolute[i] * inverseBind[i];
}

void PoseToMatrices(const BoneTransform* pose, const glm::mat4* custom, size_t count,
                    glm::mat4* local) {
  if (custom == nullptr) {
    for (size_t i = 0; i < count; ++i) local[i] = pose[i].ToMatrix();
    return;
  }
  for (size_t i = 0; i < count; ++i) local[i] = pose[i].ToMatrix() * custom[i];
}

void ToMat4(const AffineTransform* affine, size_t count, glm::mat4* out) {
  for (size_t i = 0; i < count; ++i) out[i] = ToMat4(affine[i]);
}

void PoseToPalette(const BoneTransform* pose, const AffineTransform* custom, const int32_t* parents,
                   const AffineTransform& parentMatrix, const AffineTransform* inverseBind,
                   size_t count, AffineTransform* absolute, AffineTransform* palette) {
  for (size_t i = 0; i < count; ++i) {
    AffineTransform local = ToAffine(pose[i]);
    if (custom != nullptr) Multiply(local, custom[i], &local);
    const int32_t parent = parents[i];
    Multiply(parent < 0 ? parentMatrix : absolute[parent], local, &absolute[i]);
    Multiply(absolute[i], inverseBind[i], &palette[i]);
  }
}

void LocalToPalette(const AffineTransform* local, const int32_t* parents,
                    const AffineTransform& parentMatrix, const AffineTransform* inverseBind,
                    size_t count, AffineTransform* absolute, AffineTransform* palette) {
  for (size_t i = 0; i < count; ++i) {
    const int32_t parent = parents[i];
    Multiply(parent < 0 ? parentMatrix : absolute[parent], local[i], &absolute[i]);
    Multiply(absolute[i], inverseBind[i], &palette[i]);
  }
}

}  // namespace engine
