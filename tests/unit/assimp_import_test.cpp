// The Assimp importer on Debian's assimp-testmodels: the compiled skeleton, clips and weights are
// checked against what Assimp itself reports for the same file, the importer's quirks (FBX pivot
// helpers, FBX units) are checked against Assimp's own global transforms, and the importer name
// is checked to survive the .model file.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>
#include <set>

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "content_test_model.h"
#include "engine/animation/pose.h"
#include "engine/content/content_error.h"
#include "engine/content/model_reader.h"
#include "tools/pipeline/animated_model_processor.h"
#include "tools/pipeline/assimp_importer.h"
#include "tools/pipeline/importer.h"
#include "tools/pipeline/pipeline.h"

namespace {

const std::string kModels = "/usr/share/assimp/models/";

#define SKIP_WITHOUT(file)                                  \
  if (!std::filesystem::exists(kModels + (file)))           \
  GTEST_SKIP() << "Assimp test model " << kModels << (file) \
               << " not found (install assimp-testmodels, see tools/setup.sh)"

struct Facts {
  const char* file;
};

const Facts kSkinned[] = {
    {"X/BCN_Epileptic.X"},
    {"X/Testwuson.X"},
    {"FBX/animation_with_skeleton.fbx"},
    {"FBX/huesitos.fbx"},
};

// The file read by Assimp directly, the way the importer reads it, for independent reference data.
struct Reference {
  Assimp::Importer importer;
  const aiScene* scene = nullptr;
  explicit Reference(const std::string& path) {
    scene = importer.ReadFile(path, aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                                        aiProcess_SortByPType | aiProcess_JoinIdenticalVertices |
                                        aiProcess_FlipUVs);
  }
};

int BoneNamed(const engine::AnimatedModelData& s, const std::string& name) {
  for (size_t i = 0; i < s.BoneCount(); ++i) {
    if (s.BoneNames()[i] == name) return int(i);
  }
  return -1;
}

std::vector<glm::mat4> BindAbsolute(const engine::AnimatedModelData& s) {
  std::vector<glm::mat4> local(s.BoneCount()), absolute(s.BoneCount());
  engine::PoseToMatrices(s.BonesBindPose().data(), nullptr, s.BoneCount(), local.data());
  engine::LocalToAbsolute(s.BonesParent().data(), local.data(), s.BoneCount(), glm::mat4(1.0f),
                          absolute.data());
  return absolute;
}

glm::mat4 ToGlm(const aiMatrix4x4& m) {
  glm::mat4 out;
  for (unsigned r = 0; r < 4; ++r) {
    for (unsigned c = 0; c < 4; ++c) out[int(c)][int(r)] = m[r][c];
  }
  return out;
}

float MaxDifference(const glm::mat4& a, const glm::mat4& b) {
  float worst = 0.0f;
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) worst = std::max(worst, std::abs(a[c][r] - b[c][r]));
  }
  return worst;
}

class AssimpSkinned : public ::testing::TestWithParam<Facts> {};

TEST_P(AssimpSkinned, BonesAndClipsMatchAssimp) {
  const std::string file = GetParam().file;
  SKIP_WITHOUT(file);
  Reference reference(kModels + file);
  ASSERT_NE(reference.scene, nullptr) << reference.importer.GetErrorString();
  const aiScene& ai = *reference.scene;
  // Every key, as Assimp reads it: without key reduction (key_reduction_test.cpp covers that).
  pipeline::CompileOptions everyKey;
  everyKey.keyTolerance = 0.0f;
  engine::ModelData model = pipeline::CompileModel(kModels + file, nullptr, everyKey);
  EXPECT_EQ(model.importer, "assimp");
  const engine::AnimatedModelData& s = model.skeleton;

  std::set<std::string> boneNames;
  for (unsigned m = 0; m < ai.mNumMeshes; ++m) {
    for (unsigned b = 0; b < ai.mMeshes[m]->mNumBones; ++b)
      boneNames.insert(ai.mMeshes[m]->mBones[b]->mName.C_Str());
  }
  ASSERT_FALSE(boneNames.empty());
  size_t joints = 0;
  for (uint8_t j : s.BonesIsJoint()) joints += j;
  EXPECT_EQ(joints, boneNames.size());
  for (const std::string& name : boneNames) {
    const int bone = BoneNamed(s, name);
    ASSERT_GE(bone, 0) << name;
    EXPECT_TRUE(s.BonesIsJoint()[size_t(bone)]) << name;
  }

  ASSERT_EQ(s.Animations().size(), ai.mNumAnimations);
  for (unsigned a = 0; a < ai.mNumAnimations; ++a) {
    const aiAnimation& clip = *ai.mAnimations[a];
    const engine::AnimationData& compiled = s.Animations()[a];
    EXPECT_EQ(compiled.name, clip.mName.C_Str());
    // Every key, per track, at ticks / ticks-per-second: tracks keep their own key counts, except
    // that a constant track keeps its first key alone.
    double lastTick = 0.0;
    for (unsigned c = 0; c < clip.mNumChannels; ++c) {
      const aiNodeAnim& channel = *clip.mChannels[c];
      const int bone = BoneNamed(s, channel.mNodeName.C_Str());
      if (bone < 0) continue;  // animates a node outside the skeleton
      auto track = [&](engine::TrackTarget target) -> const engine::AnimationTrack* {
        for (const engine::AnimationTrack& t : compiled.tracks) {
          if (t.bone == uint32_t(bone) && t.target == target) return &t;
        }
        return nullptr;
      };
      const engine::AnimationTrack* rotation = track(engine::TrackTarget::kRotation);
      const engine::AnimationTrack* translation = track(engine::TrackTarget::kTranslation);
      ASSERT_NE(rotation, nullptr) << channel.mNodeName.C_Str();
      ASSERT_NE(translation, nullptr) << channel.mNodeName.C_Str();
      const bool rotationCollapsed = rotation->KeyCount() == 1 && channel.mNumRotationKeys > 1;
      if (!rotationCollapsed) {
        ASSERT_EQ(rotation->KeyCount(), channel.mNumRotationKeys);
      }
      if (translation->KeyCount() != 1) {
        ASSERT_EQ(translation->KeyCount(), channel.mNumPositionKeys);
      }
      ASSERT_TRUE(compiled.RunsInRange(*rotation));
      const float* rotationTimes = compiled.Times(*rotation);
      const glm::vec4* rotationValues = compiled.Values(*rotation);
      for (unsigned k = 0; k < channel.mNumRotationKeys; ++k) {
        const unsigned stored = rotationCollapsed ? 0 : k;
        if (!rotationCollapsed) {
          EXPECT_NEAR(rotationTimes[k], channel.mRotationKeys[k].mTime / clip.mTicksPerSecond,
                      1e-5);
        }
        const aiQuaternion& q = channel.mRotationKeys[k].mValue;
        EXPECT_NEAR(rotationValues[stored].w, q.w, 1e-6f);
        EXPECT_NEAR(rotationValues[stored].x, q.x, 1e-6f);
      }
      for (unsigned k = 0; k < channel.mNumPositionKeys; ++k)
        lastTick = std::max(lastTick, channel.mPositionKeys[k].mTime);
      for (unsigned k = 0; k < channel.mNumRotationKeys; ++k)
        lastTick = std::max(lastTick, channel.mRotationKeys[k].mTime);
    }
    EXPECT_NEAR(compiled.duration, lastTick / clip.mTicksPerSecond, 1e-4) << compiled.name;
  }
}

// Each vertex keeps the 4 largest of Assimp's weights, renormalised, on the named bones; and the
// compiled model skinned at its rest pose puts every vertex where Assimp's own skinning rule
// (sum of weight * bone global * offset * vertex) does with those weights, up to the FBX unit.
TEST_P(AssimpSkinned, WeightsAndSkinningMatchAssimp) {
  const std::string file = GetParam().file;
  SKIP_WITHOUT(file);
  Reference reference(kModels + file);
  ASSERT_NE(reference.scene, nullptr);
  const aiScene& ai = *reference.scene;
  // Vertex v of a part is Assimp's vertex v only in the source's order.
  pipeline::CompileOptions sourceOrder;
  sourceOrder.vertexOrder = pipeline::VertexOrder::kSource;
  engine::ModelData model = pipeline::CompileModel(kModels + file, nullptr, sourceOrder);
  const engine::AnimatedModelData& s = model.skeleton;
  const std::vector<glm::mat4> absolute = BindAbsolute(s);
  std::vector<glm::mat4> palette(s.BoneCount());
  for (size_t i = 0; i < s.BoneCount(); ++i) palette[i] = absolute[i] * s.BonesInverseBindPose()[i];
  float unit = 1.0f;
  if (ai.mMetaData && ai.mMetaData->Get("UnitScaleFactor", unit)) unit *= 0.01f;
  std::map<std::string, glm::mat4> globalOf;
  std::function<void(const aiNode*, const glm::mat4&)> globals = [&](const aiNode* n,
                                                                     const glm::mat4& parent) {
    const glm::mat4 global = parent * ToGlm(n->mTransformation);
    globalOf.emplace(n->mName.C_Str(), global);
    for (unsigned c = 0; c < n->mNumChildren; ++c) globals(n->mChildren[c], global);
  };
  globals(ai.mRootNode, glm::mat4(1.0f));
  const glm::vec3 extent = model.boundsMax - model.boundsMin;
  const float size = std::max({extent.x, extent.y, extent.z});
  // Parts follow mesh nodes in depth-first order, one part per Assimp mesh of the node.
  std::vector<const aiMesh*> order;
  std::function<void(const aiNode*)> visit = [&](const aiNode* node) {
    for (unsigned k = 0; k < node->mNumMeshes; ++k) order.push_back(ai.mMeshes[node->mMeshes[k]]);
    for (unsigned c = 0; c < node->mNumChildren; ++c) visit(node->mChildren[c]);
  };
  visit(ai.mRootNode);
  ASSERT_EQ(order.size(), model.parts.size());
  size_t checked = 0, overFour = 0;
  for (size_t p = 0; p < order.size(); ++p) {
    const aiMesh& mesh = *order[p];
    const engine::MeshPart& part = model.parts[p];
    ASSERT_EQ(part.vertexCount, mesh.mNumVertices);
    std::vector<std::vector<std::pair<float, int>>> expected(mesh.mNumVertices);
    std::vector<glm::mat4> skinOf(mesh.mNumBones);  // bone global * offset, Assimp's rule
    std::map<int, unsigned> assimpBoneOf;
    for (unsigned b = 0; b < mesh.mNumBones; ++b) {
      const int bone = BoneNamed(s, mesh.mBones[b]->mName.C_Str());
      skinOf[b] = globalOf.at(mesh.mBones[b]->mName.C_Str()) * ToGlm(mesh.mBones[b]->mOffsetMatrix);
      assimpBoneOf[bone] = b;
      for (unsigned w = 0; w < mesh.mBones[b]->mNumWeights; ++w) {
        const aiVertexWeight& weight = mesh.mBones[b]->mWeights[w];
        if (weight.mWeight > 0.0f) expected[weight.mVertexId].emplace_back(weight.mWeight, bone);
      }
    }
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      auto& list = expected[v];
      if (list.empty()) continue;
      std::stable_sort(list.begin(), list.end(),
                       [](const auto& a, const auto& b) { return a.first > b.first; });
      if (list.size() > 4) ++overFour;
      list.resize(std::min<size_t>(list.size(), 4));
      float sum = 0.0f;
      for (const auto& e : list) sum += e.first;
      const engine::SkinnedVertex& vertex = model.vertices[part.firstVertex + v];
      float compiledSum = 0.0f;
      for (int k = 0; k < 4; ++k) compiledSum += vertex.weights[k];
      EXPECT_NEAR(compiledSum, 1.0f, 1e-5f);
      for (size_t k = 0; k < list.size(); ++k) {
        // Equal weights may come in either order; look the bone up instead of the slot.
        float got = 0.0f;
        for (int slot = 0; slot < 4; ++slot) {
          if (vertex.joints[slot] == list[k].second) got += vertex.weights[slot];
        }
        ASSERT_NEAR(got, list[k].first / sum, 1e-5f) << "part " << p << " vertex " << v;
      }
      const aiVector3D& source = mesh.mVertices[v];
      glm::vec3 reference(0.0f), compiled(0.0f);
      for (const auto& [weight, bone] : list) {
        reference += weight / sum *
                     glm::vec3(skinOf[assimpBoneOf.at(bone)] *
                               glm::vec4(source.x, source.y, source.z, 1.0f));
      }
      for (int k = 0; k < 4; ++k) {
        compiled += vertex.weights[k] *
                    glm::vec3(palette[vertex.joints[k]] * glm::vec4(vertex.position, 1.0f));
      }
      ASSERT_LT(glm::length(compiled / unit - reference), 1e-3f * size / unit)
          << "part " << p << " vertex " << v;
      ++checked;
    }
  }
  EXPECT_GT(checked, 0u);
  if (file == "FBX/animation_with_skeleton.fbx") {
    EXPECT_GT(overFour, 0u);  // the case that matters
  }
}

INSTANTIATE_TEST_SUITE_P(TestModels, AssimpSkinned, ::testing::ValuesIn(kSkinned),
                         [](const auto& info) {
                           std::string name = std::filesystem::path(info.param.file).stem();
                           for (char& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });

std::map<std::string, glm::mat4> Globals(const pipeline::RawScene& scene) {
  std::map<std::string, glm::mat4> out;
  for (size_t i = 0; i < scene.nodes.size(); ++i) {
    glm::mat4 m(1.0f);
    for (int at = int(i); at >= 0; at = scene.nodes[size_t(at)].parent)
      m = scene.nodes[size_t(at)].local.ToMatrix() * m;
    out.emplace(scene.nodes[i].name, m);
  }
  return out;
}

// Assimp can leave FBX pivots as a chain of "$AssimpFbx$" helper nodes; folded, they must leave
// every real node where Assimp's own evaluation of the pivots puts it.
TEST(AssimpImport, FbxPivotHelpersFoldIntoTheirNode) {
  const std::string file = "FBX/cubes_with_mirroring_and_pivot.fbx";
  SKIP_WITHOUT(file);
  pipeline::AssimpImportOptions keep;
  keep.keepFbxPivotHelpers = true;
  const pipeline::RawScene folded = pipeline::ImportWithAssimp(kModels + file, keep);
  const pipeline::RawScene evaluated = pipeline::ImportWithAssimp(kModels + file);
  {
    // The helpers really are there before folding, or this test shows nothing.
    Assimp::Importer importer;
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, true);
    const aiScene* ai = importer.ReadFile(kModels + file, 0);
    ASSERT_NE(ai, nullptr);
    size_t helpers = 0;
    std::function<void(const aiNode*)> count = [&](const aiNode* n) {
      helpers += std::string(n->mName.C_Str()).find("$AssimpFbx$") != std::string::npos;
      for (unsigned c = 0; c < n->mNumChildren; ++c) count(n->mChildren[c]);
    };
    count(ai->mRootNode);
    ASSERT_GT(helpers, 0u);
  }
  for (const pipeline::RawNode& node : folded.nodes)
    EXPECT_EQ(node.name.find("$AssimpFbx$"), std::string::npos) << node.name;
  EXPECT_EQ(folded.nodes.size(), evaluated.nodes.size());
  const auto a = Globals(folded), b = Globals(evaluated);
  for (const auto& [name, global] : b) {
    ASSERT_TRUE(a.count(name)) << name;
    EXPECT_LT(MaxDifference(a.at(name), global), 1e-4f) << name;
  }
}

// FBX counts in centimetres per unit; the compiled model is in metres, whatever the file's unit.
TEST(AssimpImport, FbxUnitsBecomeMetres) {
  const std::string file = "FBX/huesitos.fbx";  // UnitScaleFactor 1: centimetres
  SKIP_WITHOUT(file);
  Reference reference(kModels + file);
  ASSERT_NE(reference.scene, nullptr);
  float unit = 0.0f;
  ASSERT_TRUE(reference.scene->mMetaData->Get("UnitScaleFactor", unit));
  const pipeline::RawScene scene = pipeline::ImportWithAssimp(kModels + file);
  const auto globals = Globals(scene);
  std::function<void(const aiNode*, const glm::mat4&)> visit = [&](const aiNode* n,
                                                                   const glm::mat4& parent) {
    const glm::mat4 global = parent * ToGlm(n->mTransformation);
    const glm::mat4 expected = glm::scale(glm::mat4(1.0f), glm::vec3(unit * 0.01f)) * global;
    ASSERT_TRUE(globals.count(n->mName.C_Str())) << n->mName.C_Str();
    EXPECT_LT(MaxDifference(globals.at(n->mName.C_Str()), expected),
              1e-4f * std::max(1.0f, MaxDifference(expected, glm::mat4(0.0f))))
        << n->mName.C_Str();
    for (unsigned c = 0; c < n->mNumChildren; ++c) visit(n->mChildren[c], global);
  };
  visit(reference.scene->mRootNode, glm::mat4(1.0f));
}

TEST(AssimpImport, ImporterIsPickedByExtensionAndRecorded) {
  EXPECT_STREQ(pipeline::ImporterFor("a/b/Model.X").name, "assimp");
  EXPECT_STREQ(pipeline::ImporterFor("m.FBX").name, "assimp");
  EXPECT_STREQ(pipeline::ImporterFor("m.dae").name, "assimp");
  EXPECT_STREQ(pipeline::ImporterFor("m.glb").name, "gltf");
  EXPECT_STREQ(pipeline::ImporterFor("m.gltf").name, "gltf");
  EXPECT_EQ(pipeline::FindImporter("folder.x/model"), nullptr);
  try {
    pipeline::ImporterFor("model.obj");
    ADD_FAILURE() << "no error for an unsupported extension";
  } catch (const engine::ContentError& e) {
    EXPECT_NE(std::string(e.what()).find("model.obj"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find(".fbx"), std::string::npos);
  }
  const std::string file = "X/Testwuson.X";
  SKIP_WITHOUT(file);
  content_test::TempDir dir;
  pipeline::BuildModelFile(kModels + file, dir / "wuson.model");
  EXPECT_EQ(engine::ReadModelFile(dir / "wuson.model").importer, "assimp");
  pipeline::BuildModelFile(std::string(WALKER_SOURCE_DIR) + "/tests/data/three_joint.gltf",
                           dir / "three.model");
  EXPECT_EQ(engine::ReadModelFile(dir / "three.model").importer, "gltf");
}

}  // namespace

namespace {

// An external texture is decoded from beside the model (its Windows-style path resolved); the same
// model without its texture compiles untextured with a loud warning.
TEST(AssimpImport, ExternalTexturesLoadOrWarnLoudly) {
  const std::string file = "X/test.x";  // names ".\test.png"
  SKIP_WITHOUT(file);
  std::vector<std::string> warnings;
  const engine::ModelData model = pipeline::CompileModel(kModels + file, &warnings);
  ASSERT_EQ(model.textures.size(), 1u);
  EXPECT_GT(model.textures[0].width, 0u);
  EXPECT_EQ(model.textures[0].rgba.size(),
            size_t(model.textures[0].width) * model.textures[0].height * 4);
  bool textured = false;
  for (const engine::MaterialData& m : model.materials) textured = textured || m.texture == 0;
  EXPECT_TRUE(textured);

  content_test::TempDir dir;
  std::filesystem::copy_file(kModels + file, dir / "alone.x");
  warnings.clear();
  const engine::ModelData alone = pipeline::CompileModel(dir / "alone.x", &warnings);
  EXPECT_TRUE(alone.textures.empty());
  bool loud = false;
  for (const std::string& w : warnings)
    loud = loud || (w.find("MISSING TEXTURE") != std::string::npos &&
                    w.find("test.png") != std::string::npos);
  EXPECT_TRUE(loud);
}

}  // namespace
