// The hand-built three-joint model (tests/data/three_joint.gltf; see make_three_joint_gltf.py for
// how it was made). Hand-computed values:
//   nodes Rig T(1,0,0) -> Hip T(0,1,0) -> Knee T(0,1,0)*Rz(90) -> Ankle T(0,1,0); Body (skinned
//   mesh node) T(5,5,5), which must be ignored.
//   absolute bind: Rig T(1,0,0); Hip T(1,1,0); Knee T(1,2,0)*Rz(90); Ankle T(0,2,0)*Rz(90).
//   inverse bind:  Rig identity (not a joint); Hip T(-1,-1,0); Knee Rz(-90)*T(-1,-2,0), whose
//   translation column is Rz(-90)*(-1,-2,0) = (-2,1,0); Ankle Rz(-90)*T(0,-2,0), i.e. (-2,0,0).
#include <gtest/gtest.h>

#include <cmath>

#include "content_test_model.h"
#include "engine/content/model_reader.h"
#include "tools/pipeline/model_writer.h"
#include "tools/pipeline/pipeline.h"

namespace {

const std::string kThreeJoint = std::string(WALKER_SOURCE_DIR) + "/tests/data/three_joint.gltf";

glm::mat4 Translation(float x, float y, float z) {
  glm::mat4 m(1.0f);
  m[3] = glm::vec4(x, y, z, 1.0f);
  return m;
}

// Rotation about +Z by a quarter turn, written out by columns: x -> y, y -> -x.
glm::mat4 RotZ90(float sign) {
  glm::mat4 m(1.0f);
  m[0] = glm::vec4(0.0f, sign, 0.0f, 0.0f);
  m[1] = glm::vec4(-sign, 0.0f, 0.0f, 0.0f);
  return m;
}

void ExpectNear(const glm::mat4& a, const glm::mat4& b, const char* what) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r)
      EXPECT_NEAR(a[c][r], b[c][r], 1e-5f) << what << " [" << c << "][" << r << "]";
  }
}

class ThreeJoint : public ::testing::Test {
 protected:
  // In the source's vertex order, so vertex i is the file's vertex i.
  void SetUp() override {
    pipeline::CompileOptions sourceOrder;
    sourceOrder.vertexOrder = pipeline::VertexOrder::kSource;
    model = pipeline::CompileModel(kThreeJoint, &warnings, sourceOrder);
  }
  engine::ModelData model;
  std::vector<std::string> warnings;
};

TEST_F(ThreeJoint, BoneListIsDepthFirstWithTheNonJointRoot) {
  const auto& s = model.skeleton;
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(engine::ToVector(s.BoneNames()),
            (std::vector<std::string>{"Rig", "Hip", "Knee", "Ankle"}));
  EXPECT_EQ(engine::ToVector(s.BonesParent()), (std::vector<int32_t>{engine::kNoParent, 0, 1, 2}));
  EXPECT_EQ(engine::ToVector(s.BonesIsJoint()), (std::vector<uint8_t>{0, 1, 1, 1}));
}

TEST_F(ThreeJoint, InverseBindMatricesMatchTheHandComputedOnes) {
  const auto& s = model.skeleton;
  ExpectNear(s.BonesInverseBindPose()[0], glm::mat4(1.0f), "Rig");
  ExpectNear(s.BonesInverseBindPose()[1], Translation(-1, -1, 0), "Hip");
  ExpectNear(s.BonesInverseBindPose()[2], RotZ90(-1) * Translation(-1, -2, 0), "Knee");
  ExpectNear(s.BonesInverseBindPose()[3], RotZ90(-1) * Translation(0, -2, 0), "Ankle");
  EXPECT_NEAR(s.BonesInverseBindPose()[2][3].x, -2.0f, 1e-6f);
  EXPECT_NEAR(s.BonesInverseBindPose()[2][3].y, 1.0f, 1e-6f);
}

TEST_F(ThreeJoint, BindPoseComposesToTheHandComputedAbsolutes) {
  const auto& s = model.skeleton;
  std::vector<glm::mat4> absolute(s.BoneCount());
  for (size_t i = 0; i < s.BoneCount(); ++i) {
    glm::mat4 local = s.BonesBindPose()[i].ToMatrix();
    absolute[i] = s.BonesParent()[i] < 0 ? local : absolute[size_t(s.BonesParent()[i])] * local;
  }
  ExpectNear(absolute[0], Translation(1, 0, 0), "Rig");
  ExpectNear(absolute[1], Translation(1, 1, 0), "Hip");
  ExpectNear(absolute[2], Translation(1, 2, 0) * RotZ90(1), "Knee");
  ExpectNear(absolute[3], Translation(0, 2, 0) * RotZ90(1), "Ankle");
  for (size_t i = 1; i < 4; ++i)
    ExpectNear(absolute[i] * s.BonesInverseBindPose()[i], glm::mat4(1.0f), "palette");
}

TEST_F(ThreeJoint, VerticesAreRemappedToBonesAndRenormalised) {
  ASSERT_EQ(model.vertices.size(), 4u);
  EXPECT_EQ(model.vertices[0].joints[0], 1);  // skin joint 0 (Hip) is bone 1
  EXPECT_EQ(model.vertices[2].joints[0], 3);  // skin joint 2 (Ankle) is bone 3
  // Vertex 1 had weights 0.25/0.25 on Knee and Hip: equal weights keep their order, sum to 1.
  EXPECT_EQ(model.vertices[1].joints[0], 2);
  EXPECT_EQ(model.vertices[1].joints[1], 1);
  EXPECT_FLOAT_EQ(model.vertices[1].weights.x, 0.5f);
  EXPECT_FLOAT_EQ(model.vertices[1].weights.y, 0.5f);
  EXPECT_EQ(model.vertices[2].position, glm::vec3(0, 2, 0));
  EXPECT_EQ(model.indices, (std::vector<uint32_t>{0, 3, 1, 1, 3, 2}));
  // Normals were computed (the file has none): the triangles lie in the z = 0 plane.
  EXPECT_NEAR(std::abs(model.vertices[0].normal.z), 1.0f, 1e-6f);
  // The skinned mesh node's T(5,5,5) is ignored: bounds are the bind-pose positions.
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(model.boundsMin[i], glm::vec3(0, 1, 0)[i], 1e-6f);
    EXPECT_NEAR(model.boundsMax[i], glm::vec3(1.5f, 2, 0)[i], 1e-6f);
  }
}

// The default compile renumbers the vertices in the order the cache-ordered triangles first use
// them: 0 3 1 1 3 2 becomes 0 1 2 2 1 3, vertex 1 being the file's vertex 3, and so on.
TEST_F(ThreeJoint, VerticesAreRenumberedInFetchOrder) {
  const engine::ModelData fetch = pipeline::CompileModel(kThreeJoint);
  EXPECT_EQ(fetch.indices, (std::vector<uint32_t>{0, 1, 2, 2, 1, 3}));
  ASSERT_EQ(fetch.vertices.size(), 4u);
  const size_t sourceOf[4] = {0, 3, 1, 2};
  for (size_t v = 0; v < 4; ++v) {
    const engine::SkinnedVertex &a = fetch.vertices[v], &b = model.vertices[sourceOf[v]];
    EXPECT_EQ(a.position, b.position) << v;
    EXPECT_EQ(a.normal, b.normal) << v;
    EXPECT_EQ(a.weights, b.weights) << v;
    for (int k = 0; k < 4; ++k) EXPECT_EQ(a.joints[k], b.joints[k]) << v;
  }
}

TEST_F(ThreeJoint, ClipKeepsTracksAndBuildsTimeSortedKeyframes) {
  ASSERT_EQ(model.skeleton.Animations().size(), 1u);
  const engine::AnimationData& clip = model.skeleton.Animations()[0];
  EXPECT_EQ(clip.name, "Bend");
  EXPECT_FLOAT_EQ(clip.duration, 1.0f);
  ASSERT_EQ(clip.tracks.size(), 2u);  // sorted by bone: Hip translation, then Knee rotation
  EXPECT_EQ(clip.tracks[0].bone, 1u);
  EXPECT_EQ(clip.tracks[0].interpolation, engine::Interpolation::kStep);
  EXPECT_EQ(clip.tracks[1].bone, 2u);
  EXPECT_EQ(clip.tracks[1].target, engine::TrackTarget::kRotation);
  EXPECT_EQ(clip.tracks[1].interpolation, engine::Interpolation::kLinear);
  ASSERT_EQ(clip.keyframes.size(), 4u);
  const float times[] = {0.0f, 0.0f, 0.5f, 1.0f};
  const uint32_t bones[] = {1, 2, 1, 2};
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_FLOAT_EQ(clip.keyframes[k].time, times[k]);
    EXPECT_EQ(clip.keyframes[k].bone, bones[k]);
  }
  EXPECT_EQ(clip.keyframes[2].transform.translation, glm::vec3(0, 2, 0));  // STEP key at 0.5
  const glm::vec4 end = clip.keyframes[3].transform.rotation;              // Knee straightened
  EXPECT_NEAR(end.w, 1.0f, 1e-6f);
  EXPECT_NEAR(end.z, 0.0f, 1e-6f);
  EXPECT_EQ(clip.keyframes[3].transform.translation, glm::vec3(0, 1, 0));  // from the bind pose
}

TEST_F(ThreeJoint, MaterialIsConverted) {
  ASSERT_EQ(model.materials.size(), 1u);
  EXPECT_EQ(model.materials[0].name, "Skin");
  EXPECT_EQ(model.materials[0].diffuseColor, glm::vec4(0.8f, 0.6f, 0.4f, 1.0f));
  EXPECT_EQ(model.materials[0].texture, -1);
  EXPECT_GT(model.materials[0].specularPower, 2.0f);
}

TEST_F(ThreeJoint, CompiledFileReadsBackEqual) {
  content_test::TempDir dir;
  pipeline::BuildModelFile(kThreeJoint, dir / "three.model");
  content_test::ExpectSameModel(pipeline::CompileModel(kThreeJoint),
                                engine::ReadModelFile(dir / "three.model"));
}

}  // namespace
