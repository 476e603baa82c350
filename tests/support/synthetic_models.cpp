#include "support/synthetic_models.h"

#include <cmath>

#include "engine/animation/pose.h"

namespace testing_support {

engine::ModelData MakeChainTube(int boneCount, float segment, float radius,
                                const glm::vec4& color) {
  engine::ModelData model;
  engine::RawAnimatedModel skeleton;
  glm::mat4 absolute(1.0f);
  for (int i = 0; i < boneCount; ++i) {
    engine::BoneTransform bind;
    bind.translation = glm::vec3(0.0f, i == 0 ? 0.0f : segment, 0.0f);
    absolute = absolute * bind.ToMatrix();
    skeleton.boneNames.push_back("bone" + std::to_string(i));
    skeleton.bonesParent.push_back(i - 1);
    skeleton.bonesBindPose.push_back(bind);
    skeleton.bonesInverseBindPose.push_back(glm::inverse(absolute));
  }
  model.skeleton = engine::AnimatedModelData::Build(std::move(skeleton), "chain tube");
  constexpr int kSides = 12;
  const int rings = boneCount + 1;
  for (int ring = 0; ring < rings; ++ring) {
    const int upper = std::min(ring, boneCount - 1);
    const int lower = std::max(ring - 1, 0);
    for (int side = 0; side <= kSides; ++side) {
      const float angle = 6.2831853f * side / kSides;
      engine::SkinnedVertex v;
      v.normal = glm::vec3(std::cos(angle), 0.0f, std::sin(angle));
      v.position = glm::vec3(0.0f, ring * segment, 0.0f) + radius * v.normal;
      v.uv = glm::vec2(static_cast<float>(side) / kSides, static_cast<float>(ring) / rings);
      v.joints[0] = static_cast<uint16_t>(lower);
      v.joints[1] = static_cast<uint16_t>(upper);
      v.weights = glm::vec4(0.5f, 0.5f, 0.0f, 0.0f);
      model.vertices.push_back(v);
    }
  }
  for (int ring = 0; ring + 1 < rings; ++ring) {
    for (int side = 0; side < kSides; ++side) {
      const uint32_t a = ring * (kSides + 1) + side, b = a + 1, c = a + (kSides + 1), d = c + 1;
      for (uint32_t index : {a, c, b, b, c, d}) model.indices.push_back(index);
    }
  }
  engine::MeshPart part;
  part.indexCount = static_cast<uint32_t>(model.indices.size());
  part.vertexCount = static_cast<uint32_t>(model.vertices.size());
  model.parts.push_back(part);
  engine::MeshData mesh;
  mesh.name = "tube";
  mesh.partCount = 1;
  model.meshes.push_back(mesh);
  engine::MaterialData material;
  material.name = "tube";
  material.diffuseColor = color;
  model.materials.push_back(material);
  model.boundsMin = glm::vec3(-radius, 0.0f, -radius);
  model.boundsMax = glm::vec3(radius, boneCount * segment, radius);
  return model;
}

std::vector<engine::BoneTransform> CurlPose(const engine::ModelData& chain, float bendPerBone,
                                            float twistPerBone) {
  std::vector<engine::BoneTransform> pose = engine::ToVector(chain.skeleton.BonesBindPose());
  for (size_t i = 1; i < pose.size(); ++i) {
    const glm::quat rotation = glm::angleAxis(twistPerBone, glm::vec3(0, 1, 0)) *
                               glm::angleAxis(bendPerBone, glm::vec3(0, 0, 1));
    pose[i].rotation = glm::vec4(rotation.x, rotation.y, rotation.z, rotation.w);
  }
  return pose;
}

void AppendClips(engine::ModelData& model, std::vector<engine::AnimationData> clips) {
  engine::RawAnimatedModel skeleton = model.skeleton.ToRaw();
  for (engine::AnimationData& clip : clips) skeleton.animations.push_back(std::move(clip));
  model.skeleton = engine::AnimatedModelData::Build(std::move(skeleton), "test clips");
}

std::vector<glm::mat4> PaletteFor(const engine::ModelData& model,
                                  const std::vector<engine::BoneTransform>& pose,
                                  std::vector<glm::mat4>* absoluteOut) {
  const auto& skeleton = model.skeleton;
  const size_t count = skeleton.BoneCount();
  std::vector<glm::mat4> local(count), absolute(count), palette(count);
  engine::PoseToMatrices(pose.data(), nullptr, count, local.data());
  engine::LocalToAbsolute(skeleton.BonesParent().data(), local.data(), count, glm::mat4(1.0f),
                          absolute.data());
  engine::ComputePalette(absolute.data(), skeleton.BonesInverseBindPose().data(), count,
                         palette.data());
  if (absoluteOut) *absoluteOut = std::move(absolute);
  return palette;
}

}  // namespace testing_support
