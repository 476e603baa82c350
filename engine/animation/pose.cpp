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
                   size_t count, AffineTransform* absolute, AffineTransform* palette,
                   const ClipRestPose* rest) {
  const uint8_t* sampled = rest ? rest->sampled.data() : nullptr;
  const AffineTransform* held = rest ? rest->local.data() : nullptr;
#ifdef WALKER_AFFINE_SSE2
  // Down a chain each product waits for the one before, so the previous bone's model-space matrix
  // stays in registers for its first child (the next bone, depth-first) rather than making the
  // trip through memory.
  const AffineRegisters parentRows = LoadRegisters(parentMatrix);
  AffineRegisters previous = parentRows;
  for (size_t i = 0; i < count; ++i) {
    AffineRegisters local =
        LoadRegisters(sampled == nullptr || sampled[i] ? ToAffine(pose[i]) : held[i]);
    if (custom != nullptr) local = Multiply(local, LoadRegisters(custom[i]));
    const int32_t parent = parents[i];
    const AffineRegisters base = parent < 0 ? parentRows
                                 : static_cast<size_t>(parent) + 1 == i
                                     ? previous
                                     : LoadRegisters(absolute[parent]);
    previous = Multiply(base, local);
    Store(previous, &absolute[i]);
    Store(Multiply(previous, LoadRegisters(inverseBind[i])), &palette[i]);
  }
#else
  for (size_t i = 0; i < count; ++i) {
    AffineTransform local = sampled == nullptr || sampled[i] ? ToAffine(pose[i]) : held[i];
    if (custom != nullptr) Multiply(local, custom[i], &local);
    const int32_t parent = parents[i];
    Multiply(parent < 0 ? parentMatrix : absolute[parent], local, &absolute[i]);
    Multiply(absolute[i], inverseBind[i], &palette[i]);
  }
#endif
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
