// The glTF details the importer and processor must get right, each on a small generated file:
// joint and weight encodings, more than four influences, missing inverse bind matrices, rigid
// meshes on joints, several skins, morph targets, and malformed input that must give errors.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "content_test_model.h"
#include "engine/content/content_error.h"
#include "engine/content/track_evaluator.h"
#include "pipeline_test_gltf.h"
#include "tools/pipeline/pipeline.h"

namespace {

using nlohmann::json;
using pipeline_test::GltfBuilder;

const std::vector<float> kPositions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
const std::vector<uint16_t> kIndices = {0, 1, 2, 2, 1, 3};
const std::vector<float> kTriangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};  // for non-indexed primitives

struct Compiled {
  engine::ModelData model;
  std::vector<std::string> warnings;
};

Compiled Compile(GltfBuilder& b, const content_test::TempDir& dir) {
  const std::string path = dir / "case.gltf";
  b.Write(path);
  Compiled c;
  c.model = pipeline::CompileModel(path, &c.warnings);
  return c;
}

json Primitive(int positions, int indices = -1) {
  json primitive = {{"attributes", {{"POSITION", positions}}}};
  if (indices >= 0) primitive["indices"] = indices;
  return primitive;
}

json MeshOf(const json& primitive) {
  json mesh;
  mesh["primitives"] = json::array({primitive});
  return mesh;
}

// One clip with one sampler and one channel.
json Clip(int input, int output, const char* interpolation, int node, const char* path) {
  json sampler = {{"input", input}, {"output", output}, {"interpolation", interpolation}};
  json target = {{"node", node}, {"path", path}};
  json channel = {{"sampler", 0}, {"target", target}};
  json clip;
  clip["samplers"] = json::array({sampler});
  clip["channels"] = json::array({channel});
  return clip;
}

bool HasWarning(const Compiled& c, const std::string& words) {
  for (const std::string& w : c.warnings) {
    if (w.find(words) != std::string::npos) return true;
  }
  return false;
}

// Expects CompileModel to fail with a ContentError that names the file and mentions `words`.
void ExpectCompileError(GltfBuilder& b, const content_test::TempDir& dir,
                        const std::string& words) {
  const std::string path = dir / "bad.gltf";
  b.Write(path);
  try {
    pipeline::CompileModel(path);
    ADD_FAILURE() << "no error; expected one mentioning '" << words << "'";
  } catch (const engine::ContentError& e) {
    EXPECT_EQ(e.File(), path);
    EXPECT_NE(e.Problem().find(words), std::string::npos) << e.what();
  }
}

TEST(PipelineGltf, U8JointsAndNormalisedU8Weights) {
  content_test::TempDir dir;
  GltfBuilder b;
  int pos = b.Floats(kPositions, "VEC3");
  int idx = b.Add(kIndices, GltfBuilder::kU16, "SCALAR");
  int joints = b.Add(std::vector<uint8_t>{0, 1, 0, 0, 1, 0, 0, 0, 2, 1, 0, 0, 2, 0, 0, 0},
                     GltfBuilder::kU8, "VEC4");
  int weights =
      b.Add(std::vector<uint8_t>{255, 0, 0, 0, 51, 204, 0, 0, 128, 127, 0, 0, 255, 0, 0, 0},
            GltfBuilder::kU8, "VEC4", true);
  pipeline_test::AddSkinnedScene(b, 3, pos, idx, {{"JOINTS_0", joints}, {"WEIGHTS_0", weights}});
  Compiled c = Compile(b, dir);
  ASSERT_EQ(c.model.vertices.size(), 4u);
  const engine::SkinnedVertex& v1 = c.model.vertices[1];
  EXPECT_EQ(v1.joints[0], 0);  // 204/255 on joint 0 comes first
  EXPECT_EQ(v1.joints[1], 1);
  EXPECT_NEAR(v1.weights.x, 0.8f, 1e-6f);
  EXPECT_NEAR(v1.weights.y, 0.2f, 1e-6f);
  const engine::SkinnedVertex& v2 = c.model.vertices[2];
  EXPECT_EQ(v2.joints[0], 2);
  EXPECT_NEAR(v2.weights.x + v2.weights.y, 1.0f, 1e-6f);
  EXPECT_NEAR(v2.weights.x, 128.0f / 255.0f, 1e-6f);
}

TEST(PipelineGltf, U16JointsAndNormalisedU16Weights) {
  content_test::TempDir dir;
  GltfBuilder b;
  int pos = b.Floats(kPositions, "VEC3");
  int idx = b.Add(kIndices, GltfBuilder::kU16, "SCALAR");
  int joints = b.Add(std::vector<uint16_t>{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0},
                     GltfBuilder::kU16, "VEC4");
  int weights = b.Add(
      std::vector<uint16_t>{65535, 0, 0, 0, 65535, 0, 0, 0, 65535, 0, 0, 0, 16384, 16384, 0, 0},
      GltfBuilder::kU16, "VEC4", true);
  pipeline_test::AddSkinnedScene(b, 2, pos, idx, {{"JOINTS_0", joints}, {"WEIGHTS_0", weights}});
  Compiled c = Compile(b, dir);
  EXPECT_EQ(c.model.vertices[0].joints[0], 1);
  EXPECT_FLOAT_EQ(c.model.vertices[0].weights.x, 1.0f);
  EXPECT_FLOAT_EQ(c.model.vertices[3].weights.x, 0.5f);
  EXPECT_FLOAT_EQ(c.model.vertices[3].weights.y, 0.5f);
}

TEST(PipelineGltf, MoreThanFourInfluencesKeepTheLargestFourWithAWarning) {
  content_test::TempDir dir;
  GltfBuilder b;
  int pos = b.Floats(kPositions, "VEC3");
  int idx = b.Add(kIndices, GltfBuilder::kU16, "SCALAR");
  std::vector<uint16_t> j0(16, 0), j1(16, 0);
  std::vector<float> w0(16, 0.0f), w1(16, 0.0f);
  for (int v = 0; v < 4; ++v) {
    j0[4 * v] = 0, w0[4 * v] = 1.0f;  // plain vertices...
  }
  // ...except vertex 2: six influences 0.05, 0.1, 0.3, 0.2, 0.15, 0.2 on joints 0..5.
  const float w[6] = {0.05f, 0.1f, 0.3f, 0.2f, 0.15f, 0.2f};
  for (int k = 0; k < 4; ++k) j0[8 + size_t(k)] = uint16_t(k), w0[8 + size_t(k)] = w[k];
  for (int k = 0; k < 2; ++k) j1[8 + size_t(k)] = uint16_t(4 + k), w1[8 + size_t(k)] = w[4 + k];
  int joints0 = b.Add(j0, GltfBuilder::kU16, "VEC4");
  int joints1 = b.Add(j1, GltfBuilder::kU16, "VEC4");
  int weights0 = b.Floats(w0, "VEC4");
  int weights1 = b.Floats(w1, "VEC4");
  pipeline_test::AddSkinnedScene(b, 6, pos, idx,
                                 {{"JOINTS_0", joints0},
                                  {"WEIGHTS_0", weights0},
                                  {"JOINTS_1", joints1},
                                  {"WEIGHTS_1", weights1}});
  Compiled c = Compile(b, dir);
  EXPECT_TRUE(HasWarning(c, "more than 4 influences"));
  const engine::SkinnedVertex& v = c.model.vertices[2];
  // Kept: 0.3 (joint 2), 0.2 (joint 3), 0.2 (joint 5), 0.15 (joint 4); sum 0.85.
  EXPECT_EQ(v.joints[0], 2);
  EXPECT_EQ(v.joints[1], 3);
  EXPECT_EQ(v.joints[2], 5);
  EXPECT_EQ(v.joints[3], 4);
  EXPECT_NEAR(v.weights.x, 0.3f / 0.85f, 1e-6f);
  EXPECT_NEAR(v.weights.w, 0.15f / 0.85f, 1e-6f);
  EXPECT_NEAR(v.weights.x + v.weights.y + v.weights.z + v.weights.w, 1.0f, 1e-6f);
}

TEST(PipelineGltf, MissingInverseBindMatricesMeanIdentity) {
  content_test::TempDir dir;
  GltfBuilder b;
  int pos = b.Floats(kPositions, "VEC3");
  int idx = b.Add(kIndices, GltfBuilder::kU16, "SCALAR");
  int joints = b.Add(std::vector<uint16_t>(16, 0), GltfBuilder::kU16, "VEC4");
  int weights = b.Floats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
  pipeline_test::AddSkinnedScene(b, 2, pos, idx, {{"JOINTS_0", joints}, {"WEIGHTS_0", weights}},
                                 false);
  Compiled c = Compile(b, dir);
  for (const glm::mat4& m : c.model.skeleton.BonesInverseBindPose()) EXPECT_EQ(m, glm::mat4(1.0f));
  EXPECT_EQ(engine::ToVector(c.model.skeleton.BonesIsJoint()), (std::vector<uint8_t>{1, 1}));
}

TEST(PipelineGltf, RigidMeshOnAJointBecomesABoneAtWeightOne) {
  content_test::TempDir dir;
  GltfBuilder b;
  int pos = b.Floats(kPositions, "VEC3");
  int idx = b.Add(kIndices, GltfBuilder::kU16, "SCALAR");
  int joints = b.Add(std::vector<uint16_t>(16, 0), GltfBuilder::kU16, "VEC4");
  int weights = b.Floats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
  pipeline_test::AddSkinnedScene(b, 2, pos, idx, {{"JOINTS_0", joints}, {"WEIGHTS_0", weights}});
  // A sword under joint J1, with its own offset, and a mesh of its own.
  b.doc["nodes"][1]["children"] = {3};
  b.doc["nodes"].push_back({{"name", "Sword"}, {"mesh", 1}, {"translation", {0.5, 0, 0}}});
  b.doc["meshes"].push_back(MeshOf(Primitive(b.Floats(kTriangle, "VEC3"))));
  Compiled c = Compile(b, dir);
  const auto& s = c.model.skeleton;
  ASSERT_EQ(s.BoneCount(), 3u);
  EXPECT_EQ(s.BoneNames()[2], "Sword");
  EXPECT_EQ(s.BonesParent()[2], 1);
  EXPECT_EQ(s.BonesIsJoint()[2], 0);
  EXPECT_EQ(s.BonesInverseBindPose()[2], glm::mat4(1.0f));
  ASSERT_EQ(c.model.meshes.size(), 2u);  // depth-first: the sword (under J0/J1) comes first
  EXPECT_EQ(c.model.meshes[0].name, "Sword");
  const engine::MeshPart& sword = c.model.parts[c.model.meshes[0].firstPart];
  EXPECT_EQ(sword.indexCount, 3u);  // non-indexed: the indices are generated
  for (uint32_t v = sword.firstVertex; v < sword.firstVertex + sword.vertexCount; ++v) {
    EXPECT_EQ(c.model.vertices[v].joints[0], 2);
    EXPECT_EQ(c.model.vertices[v].weights, glm::vec4(1, 0, 0, 0));
  }
  // The sword's bind-pose bounds include J1's (0,1,0) and its own (0.5,0,0).
  EXPECT_FLOAT_EQ(c.model.boundsMax.x, 1.5f);
  EXPECT_FLOAT_EQ(c.model.boundsMax.y, 2.0f);
  EXPECT_EQ(c.model.vertices[sword.firstVertex + 1].position, glm::vec3(1, 0, 0));  // as authored
}

TEST(PipelineGltf, ModelWithoutSkinGetsOneBonePerMeshNode) {
  content_test::TempDir dir;
  GltfBuilder b;
  int pos = b.Floats(kPositions, "VEC3");
  int idx = b.Add(kIndices, GltfBuilder::kU16, "SCALAR");
  b.doc["nodes"] = {
      {{"name", "Group"}, {"translation", {0, 0, 3}}, {"children", {1, 2}}},
      {{"name", "A"}, {"mesh", 0}},
      {{"name", "B"}, {"mesh", 0}, {"matrix", {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 0, 0, 1}}}};
  b.doc["scenes"] = {{{"nodes", {0}}}};
  b.doc["meshes"] = json::array({MeshOf(Primitive(pos, idx))});
  Compiled c = Compile(b, dir);
  const auto& s = c.model.skeleton;
  EXPECT_EQ(engine::ToVector(s.BoneNames()), (std::vector<std::string>{"Group", "A", "B"}));
  EXPECT_EQ(engine::ToVector(s.BonesParent()), (std::vector<int32_t>{-1, 0, 0}));
  EXPECT_NEAR(s.BonesBindPose()[2].scale.x, 2.0f, 1e-6f);  // matrix split into TRS
  EXPECT_NEAR(s.BonesBindPose()[2].translation.x, 1.0f, 1e-6f);
  EXPECT_EQ(c.model.vertices[0].joints[0], 1);
  EXPECT_EQ(c.model.vertices[4].joints[0], 2);
  EXPECT_EQ(c.model.materials.size(), 1u);     // the default material
  EXPECT_FLOAT_EQ(c.model.boundsMax.x, 3.0f);  // B: 2*1 + 1
  EXPECT_FLOAT_EQ(c.model.boundsMin.z, 3.0f);
}

TEST(PipelineGltf, SeveralSkinsAreSupportedAndConflictsRefused) {
  content_test::TempDir dir;
  GltfBuilder b;
  int pos = b.Floats(kPositions, "VEC3");
  int idx = b.Add(kIndices, GltfBuilder::kU16, "SCALAR");
  int joints = b.Add(std::vector<uint16_t>{0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0},
                     GltfBuilder::kU16, "VEC4");
  int weights = b.Floats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
  pipeline_test::AddSkinnedScene(b, 3, pos, idx, {{"JOINTS_0", joints}, {"WEIGHTS_0", weights}});
  // A second mesh node using a skin over joints J2 and J1, in that order.
  b.doc["nodes"].push_back({{"name", "Other"}, {"mesh", 0}, {"skin", 1}});
  b.doc["scenes"][0]["nodes"].push_back(4);
  int inverse = b.Floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -2, 0, 1,
                          1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1},
                         "MAT4");
  b.doc["skins"].push_back({{"joints", {2, 1}}, {"inverseBindMatrices", inverse}});
  Compiled c = Compile(b, dir);
  ASSERT_EQ(c.model.vertices.size(), 8u);
  EXPECT_EQ(c.model.vertices[2].joints[0], 1);  // first skin: joint 1 is J1
  EXPECT_EQ(c.model.vertices[4].joints[0], 2);  // second skin: joint 0 is J2
  EXPECT_EQ(c.model.vertices[6].joints[0], 1);  // second skin: joint 1 is J1

  // The same joint with another inverse bind matrix cannot be one bone.
  b.doc["skins"][1]["inverseBindMatrices"] = b.Floats(std::vector<float>(32, 0.5f), "MAT4");
  ExpectCompileError(b, dir, "different inverse bind");
}

TEST(PipelineGltf, MorphTargetsAreIgnoredWithAWarning) {
  content_test::TempDir dir;
  GltfBuilder b;
  int pos = b.Floats(kPositions, "VEC3");
  int idx = b.Add(kIndices, GltfBuilder::kU16, "SCALAR");
  int delta = b.Floats(std::vector<float>(12, 0.1f), "VEC3");
  b.doc["nodes"] = {{{"name", "Blob"}, {"mesh", 0}}};
  json primitive = Primitive(pos, idx);
  primitive["targets"] = json::array({json{{"POSITION", delta}}});
  json mesh = MeshOf(primitive);
  mesh["weights"] = {0.5};
  b.doc["meshes"] = json::array({mesh});
  int t = b.Floats({0, 1}, "SCALAR");
  int w = b.Floats({0, 1}, "SCALAR");
  json clip = Clip(t, w, "LINEAR", 0, "weights");
  clip["name"] = "Morph";
  b.doc["animations"] = json::array({clip});
  Compiled c = Compile(b, dir);
  EXPECT_TRUE(HasWarning(c, "morph targets"));
  EXPECT_TRUE(HasWarning(c, "morph target weights"));
  EXPECT_EQ(c.model.vertices[0].position, glm::vec3(0.0f));
  ASSERT_EQ(c.model.skeleton.Animations().size(), 1u);
  EXPECT_TRUE(c.model.skeleton.Animations()[0].tracks.empty());
}

TEST(PipelineGltf, CubicSplineKeepsTangentsAndUnnamedClipGetsAName) {
  content_test::TempDir dir;
  GltfBuilder b;
  int pos = b.Floats(kTriangle, "VEC3");
  b.doc["nodes"] = {{{"name", "Box"}, {"mesh", 0}}};
  b.doc["meshes"] = json::array({MeshOf(Primitive(pos))});
  int t = b.Floats({0, 2}, "SCALAR");
  // in-tangent, value, out-tangent per key
  int v = b.Floats({0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 4, 0, 0, 0, 0, 0}, "VEC3");
  b.doc["animations"] = json::array({Clip(t, v, "CUBICSPLINE", 0, "translation")});
  Compiled c = Compile(b, dir);
  ASSERT_EQ(c.model.skeleton.Animations().size(), 1u);
  const engine::AnimationData& clip = c.model.skeleton.Animations()[0];
  EXPECT_EQ(clip.name, "clip0");
  EXPECT_FLOAT_EQ(clip.duration, 2.0f);
  ASSERT_EQ(clip.tracks.size(), 1u);
  EXPECT_EQ(clip.tracks[0].interpolation, engine::Interpolation::kCubicSpline);
  ASSERT_EQ(clip.tracks[0].ValueCount(), 6u);
  ASSERT_TRUE(clip.RunsInRange(clip.tracks[0]));
  EXPECT_EQ(clip.Values(clip.tracks[0])[2], glm::vec4(1, 0, 0, 0));  // out-tangent of key 0
  EXPECT_EQ(clip.Values(clip.tracks[0])[4], glm::vec4(4, 0, 0, 0));
}

TEST(PipelineGltf, OutOfRangeJointIndexIsAnError) {
  content_test::TempDir dir;
  GltfBuilder b;
  int pos = b.Floats(kPositions, "VEC3");
  int idx = b.Add(kIndices, GltfBuilder::kU16, "SCALAR");
  int joints = b.Add(std::vector<uint16_t>{0, 0, 0, 0, 7, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
                     GltfBuilder::kU16, "VEC4");
  int weights = b.Floats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
  pipeline_test::AddSkinnedScene(b, 3, pos, idx, {{"JOINTS_0", joints}, {"WEIGHTS_0", weights}});
  ExpectCompileError(b, dir, "uses joint 7 but the skin has 3");
}

TEST(PipelineGltf, NaNKeysAreErrors) {
  content_test::TempDir dir;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int which = 0; which < 2; ++which) {
    GltfBuilder b;
    int pos = b.Floats(kTriangle, "VEC3");
    b.doc["nodes"] = {{{"name", "Box"}, {"mesh", 0}}};
    b.doc["meshes"] = json::array({MeshOf(Primitive(pos))});
    int t = b.Floats({0, which == 0 ? nan : 1.0f}, "SCALAR");
    int v = b.Floats({0, 0, 0, which == 1 ? nan : 1.0f, 0, 0}, "VEC3");
    b.doc["animations"] = json::array({Clip(t, v, "LINEAR", 0, "translation")});
    ExpectCompileError(b, dir,
                       which == 0 ? "key times holds a value that is not finite"
                                  : "key values holds a value that is not finite");
  }
}

TEST(PipelineGltf, TwoChannelsOfOneTargetKeepTheFirstWithAWarning) {
  // glTF allows one channel per node and path in an animation; the runtime model refuses two
  // tracks of one channel (AnimatedModelData::Build), so the pipeline keeps the first.
  content_test::TempDir dir;
  GltfBuilder b;
  int pos = b.Floats(kTriangle, "VEC3");
  b.doc["nodes"] = {{{"name", "Box"}, {"mesh", 0}}};
  b.doc["meshes"] = json::array({MeshOf(Primitive(pos))});
  int t = b.Floats({0, 1}, "SCALAR");
  int first = b.Floats({0, 0, 0, 1, 0, 0}, "VEC3");
  int second = b.Floats({0, 0, 0, 0, 3, 0}, "VEC3");
  json clip = Clip(t, first, "LINEAR", 0, "translation");
  clip["samplers"].push_back({{"input", t}, {"output", second}, {"interpolation", "LINEAR"}});
  json channel = clip["channels"][0];
  channel["sampler"] = 1;
  clip["channels"].push_back(channel);
  b.doc["animations"] = json::array({clip});
  Compiled c = Compile(b, dir);
  EXPECT_TRUE(HasWarning(c, "animates a channel twice; the first one is kept"));
  ASSERT_EQ(c.model.skeleton.Animations().size(), 1u);
  const engine::AnimationData& compiled = c.model.skeleton.Animations()[0];
  ASSERT_EQ(compiled.tracks.size(), 1u);
  EXPECT_EQ(engine::SampleTrack(compiled, compiled.tracks[0], 1.0f), glm::vec4(1, 0, 0, 0));
}

TEST(PipelineGltf, MalformedDocumentsGiveErrors) {
  content_test::TempDir dir;
  {
    GltfBuilder b;  // accessor count past the end of its buffer view
    int pos = b.Floats(kTriangle, "VEC3");
    b.doc["accessors"][size_t(pos)]["count"] = 400;
    b.doc["nodes"] = {{{"mesh", 0}}};
    b.doc["meshes"] = json::array({MeshOf(Primitive(pos))});
    ExpectCompileError(b, dir, "");
  }
  {
    GltfBuilder b;  // index past the vertex count
    int pos = b.Floats(kPositions, "VEC3");
    int idx = b.Add(std::vector<uint16_t>{0, 1, 9}, GltfBuilder::kU16, "SCALAR");
    b.doc["nodes"] = {{{"mesh", 0}}};
    b.doc["meshes"] = json::array({MeshOf(Primitive(pos, idx))});
    ExpectCompileError(b, dir, "index 9 is past");
  }
  {
    GltfBuilder b;  // a node cycle
    b.doc["nodes"] = {{{"children", {1}}}, {{"children", {0}}}};
    ExpectCompileError(b, dir, "");
  }
  {
    GltfBuilder b;  // wrong number of output values
    int pos = b.Floats(kTriangle, "VEC3");
    b.doc["nodes"] = {{{"mesh", 0}}};
    b.doc["meshes"] = json::array({MeshOf(Primitive(pos))});
    int t = b.Floats({0, 1, 2}, "SCALAR");
    int v = b.Floats({0, 0, 0, 1, 0, 0}, "VEC3");
    b.doc["animations"] = json::array({Clip(t, v, "LINEAR", 0, "translation")});
    ExpectCompileError(b, dir, "2 values for 3 keys");
  }
  for (const char* text : {"", "{", "not json at all", "glTF\x02\0\0\0garbage"}) {
    const std::string path = dir / "junk.gltf";
    std::ofstream(path, std::ios::binary) << text;
    EXPECT_THROW(pipeline::CompileModel(path), engine::ContentError) << text;
  }
  EXPECT_THROW(pipeline::CompileModel(dir / "missing.glb"), engine::ContentError);
}

TEST(PipelineGltf, FlippedBytesInAGltfNeverCrash) {
  std::ifstream in(std::string(WALKER_SOURCE_DIR) + "/tests/data/three_joint.gltf",
                   std::ios::binary);
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(good.empty());
  content_test::TempDir dir;
  const std::string path = dir / "flipped.gltf";
  size_t refused = 0, tried = 0;
  for (size_t at = 0; at < good.size(); at += 7) {
    std::string bytes = good;
    bytes[at] = char(bytes[at] ^ 0x21);
    std::ofstream(path, std::ios::binary) << bytes;
    ++tried;
    try {
      pipeline::CompileModel(path);
    } catch (const engine::ContentError&) {
      ++refused;
    }
  }
  EXPECT_GT(refused, 0u);
  EXPECT_LT(refused, tried);
}

TEST(PipelineGltf, TruncatedGlbIsAnError) {
  const std::string source = std::string(WALKER_SHARED_ASSETS) + "/greenman_hat.glb";
  std::ifstream in(source, std::ios::binary);
  if (!in) GTEST_SKIP() << "shared test models not found at " << WALKER_SHARED_ASSETS;
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  content_test::TempDir dir;
  const std::string path = dir / "cut.glb";
  for (size_t size :
       {size_t(0), size_t(11), size_t(20), size_t(100), good.size() / 2, good.size() - 1}) {
    std::ofstream(path, std::ios::binary) << good.substr(0, size);
    EXPECT_THROW(pipeline::CompileModel(path), engine::ContentError) << "size " << size;
  }
}

}  // namespace
