// The two importers agree: a glTF model read by the glTF importer and the same file read through
// Assimp's glTF reader compile to the same skeleton, and every clip poses the joints and the
// skinned vertices alike, within float tolerance.

#include <gtest/gtest.h>

#include <filesystem>

#include "engine/animation/pose.h"
#include "engine/animation/track_sampler.h"
#include "tools/pipeline/animated_model_processor.h"
#include "tools/pipeline/assimp_importer.h"
#include "tools/pipeline/gltf_importer.h"

namespace {

struct Posed {
  std::vector<glm::mat4> absolute;
  std::vector<glm::vec3> skinned;  // per vertex
};

// Poses `model` at `time` of `clip` (or the rest pose for clip < 0) and skins every vertex.
Posed Pose(const engine::ModelData& model, int clip, float time) {
  const engine::AnimatedModelData& s = model.skeleton;
  std::vector<engine::BoneTransform> pose = engine::ToVector(s.BonesBindPose());
  if (clip >= 0) {
    engine::TrackSampler sampler;
    sampler.Bind(&s.Animations()[size_t(clip)]);
    sampler.Sample(time, pose.data(), pose.size());
  }
  std::vector<glm::mat4> local(s.BoneCount()), palette(s.BoneCount());
  Posed out;
  out.absolute.resize(s.BoneCount());
  engine::PoseToMatrices(pose.data(), nullptr, pose.size(), local.data());
  engine::LocalToAbsolute(s.BonesParent().data(), local.data(), s.BoneCount(), glm::mat4(1.0f),
                          out.absolute.data());
  engine::ComputePalette(out.absolute.data(), s.BonesInverseBindPose().data(), s.BoneCount(),
                         palette.data());
  for (const engine::SkinnedVertex& v : model.vertices) {
    glm::vec3 p(0.0f);
    for (int k = 0; k < 4; ++k)
      p += v.weights[k] * glm::vec3(palette[v.joints[k]] * glm::vec4(v.position, 1.0f));
    out.skinned.push_back(p);
  }
  return out;
}

engine::ModelData Process(const pipeline::RawScene& scene) {
  pipeline::AnimatedModelProcessor processor(scene);
  return processor.Process();
}

int BoneNamed(const engine::AnimatedModelData& s, const std::string& name) {
  for (size_t i = 0; i < s.BoneCount(); ++i) {
    if (s.BoneNames()[i] == name) return int(i);
  }
  return -1;
}

class ImportersAgree : public ::testing::TestWithParam<const char*> {};

TEST_P(ImportersAgree, SameSkeletonAndPoses) {
  const std::string path = std::string(WALKER_SHARED_ASSETS) + "/" + GetParam();
  if (!std::filesystem::exists(path))
    GTEST_SKIP() << "shared test models not found at " << WALKER_SHARED_ASSETS;
  const engine::ModelData gltf = Process(pipeline::ImportGltf(path));
  const engine::ModelData assimp = Process(pipeline::ImportWithAssimp(path));
  const engine::AnimatedModelData& a = gltf.skeleton;
  const engine::AnimatedModelData& b = assimp.skeleton;
  const glm::vec3 extent = gltf.boundsMax - gltf.boundsMin;
  const float tolerance = 1e-3f * std::max({extent.x, extent.y, extent.z});

  // The same joints, under the same parents.
  std::vector<int> match(a.BoneCount(), -1);
  size_t joints = 0;
  for (size_t i = 0; i < a.BoneCount(); ++i) {
    if (!a.BonesIsJoint()[i]) continue;
    ++joints;
    match[i] = BoneNamed(b, a.BoneNames()[i]);
    ASSERT_GE(match[i], 0) << "joint " << a.BoneNames()[i] << " is missing through Assimp";
    EXPECT_TRUE(b.BonesIsJoint()[size_t(match[i])]) << a.BoneNames()[i];
    const int parent = a.BonesParent()[i];
    if (parent >= 0 && a.BonesIsJoint()[size_t(parent)]) {
      EXPECT_EQ(b.BonesParent()[size_t(match[i])], match[size_t(parent)]) << a.BoneNames()[i];
    }
  }
  size_t assimpJoints = 0;
  for (uint8_t j : b.BonesIsJoint()) assimpJoints += j;
  EXPECT_EQ(assimpJoints, joints);
  ASSERT_EQ(gltf.vertices.size() > 0, true);

  // Vertex order differs (Assimp merges identical vertices); pair them by their rest position.
  const Posed restA = Pose(gltf, -1, 0.0f), restB = Pose(assimp, -1, 0.0f);
  std::vector<size_t> vertexMatch(gltf.vertices.size());
  for (size_t v = 0; v < gltf.vertices.size(); ++v) {
    float best = 1e30f;
    for (size_t w = 0; w < assimp.vertices.size(); ++w) {
      const float d = glm::length(restA.skinned[v] - restB.skinned[w]) +
                      glm::length(gltf.vertices[v].uv - assimp.vertices[w].uv);
      if (d < best) {
        best = d;
        vertexMatch[v] = w;
      }
    }
    ASSERT_LT(best, tolerance) << "vertex " << v << " has no counterpart through Assimp";
  }

  ASSERT_EQ(a.Animations().size(), b.Animations().size());
  ASSERT_FALSE(a.Animations().empty());
  for (size_t c = 0; c < a.Animations().size(); ++c) {
    EXPECT_EQ(a.Animations()[c].name, b.Animations()[c].name);
    EXPECT_NEAR(a.Animations()[c].duration, b.Animations()[c].duration, 1e-3f);
    for (float f : {0.0f, 0.25f, 0.5f, 0.9f}) {
      const float time = f * a.Animations()[c].duration;
      const Posed pa = Pose(gltf, int(c), time), pb = Pose(assimp, int(c), time);
      for (size_t i = 0; i < a.BoneCount(); ++i) {
        if (match[i] < 0) continue;
        const glm::mat4& ma = pa.absolute[i];
        const glm::mat4& mb = pb.absolute[size_t(match[i])];
        for (int col = 0; col < 4; ++col) {
          ASSERT_LT(glm::length(ma[col] - mb[col]), col == 3 ? tolerance : 1e-3f)
              << a.Animations()[c].name << " at " << time << " joint " << a.BoneNames()[i];
        }
      }
      for (size_t v = 0; v < gltf.vertices.size(); ++v) {
        ASSERT_LT(glm::length(pa.skinned[v] - pb.skinned[vertexMatch[v]]), tolerance)
            << a.Animations()[c].name << " at " << time << " vertex " << v;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(SharedAssets, ImportersAgree,
                         ::testing::Values("greenman.glb", "rigged_figure.glb"),
                         [](const auto& info) {
                           return std::filesystem::path(info.param).stem().string();
                         });

}  // namespace
