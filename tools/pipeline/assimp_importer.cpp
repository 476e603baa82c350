#include "tools/pipeline/assimp_importer.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <unordered_map>
#include <utility>

#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/matrix_decompose.hpp>

#include "engine/content/content_error.h"
#include "engine/content/content_format.h"
#include "engine/content/texture_codec.h"
#include "tools/pipeline/influence_reduction.h"
#include "tools/pipeline/nesting_guard.h"
#include "tools/pipeline/raw_scene_codec.h"

namespace pipeline {
namespace {

using engine::ContentError;
namespace cf = engine::content_format;

constexpr const char* kPivotMarker = "_$AssimpFbx$_";
constexpr double kFallbackTicksPerSecond = 25.0;  // what Assimp's own tools assume
constexpr int kMaxNodeDepth = 512;                // deeper trees are refused

glm::mat4 ToGlm(const aiMatrix4x4& m) {
  // Assimp stores rows (a1..a4 is the first row, translation in a4, b4, c4); glm stores columns.
  glm::mat4 out;
  for (unsigned r = 0; r < 4; ++r) {
    for (unsigned c = 0; c < 4; ++c) out[int(c)][int(r)] = m[r][c];
  }
  return out;
}

bool Finite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (!std::isfinite(m[c][r])) return false;
    }
  }
  return true;
}

bool Finite(const aiVector3D& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

float MaxDifference(const glm::mat4& a, const glm::mat4& b) {
  float worst = 0.0f;
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) worst = std::max(worst, std::abs(a[c][r] - b[c][r]));
  }
  return worst;
}

bool IsIdentity(const glm::mat4& m) {
  return MaxDifference(m, glm::mat4(1.0f)) < 1e-6f;
}

// Reads one source model into a RawScene; each Add* step fills one part of the raw tree.
class SceneBuilder {
 public:
  SceneBuilder(const aiScene& ai, const std::string& path, RawScene& scene)
      : ai_(ai), path_(path), scene_(scene) {}

  void Build() {
    if (!ai_.mRootNode) Fail("the scene has no root node");
    CollectAnimatedNodeNames();
    AddNodes(ai_.mRootNode);
    for (size_t i = 0; i < scene_.nodes.size(); ++i) {
      if (scene_.nodes[i].parent == -1) scene_.roots.push_back(int(i));
    }
    AddMaterials();
    AddMeshes();
    AddClips();
    ApplyUnitScale();
  }

 private:
  struct MeshNode {
    int node;              // in scene_.nodes
    const aiNode* source;  // holds the mesh list
    glm::mat4 global;      // the source's global transform of the node
  };

  [[noreturn]] void Fail(const std::string& problem) const { throw ContentError(path_, problem); }

  void CollectAnimatedNodeNames() {
    for (unsigned a = 0; a < ai_.mNumAnimations; ++a) {
      const aiAnimation* clip = ai_.mAnimations[a];
      if (!clip) Fail("animation " + std::to_string(a) + " is missing");
      for (unsigned c = 0; c < clip->mNumChannels; ++c) {
        if (!clip->mChannels || !clip->mChannels[c])
          Fail("animation " + std::to_string(a) + " has a missing channel");
        animated_.insert(clip->mChannels[c]->mNodeName.C_Str());
      }
    }
  }

  int AddNode(std::string name, int parent, const glm::mat4& local) {
    const int index = int(scene_.nodes.size());
    if (name.empty()) name = "node" + std::to_string(index);
    const std::string label = "node '" + name + "'";
    if (!Finite(local)) Fail(label + " has a transform that is not finite");
    glm::vec3 scale, translation, skew;
    glm::quat rotation;
    glm::vec4 perspective;
    if (!glm::decompose(local, scale, rotation, translation, skew, perspective))
      Fail(label + " has a matrix that cannot be split into translation, rotation and scale");
    RawNode node;
    node.name = name;
    node.parent = parent;
    node.local.translation = translation;
    node.local.rotation = glm::vec4(rotation.x, rotation.y, rotation.z, rotation.w);
    node.local.scale = scale;
    for (int i = 0; i < 4; ++i) {
      if (!std::isfinite(node.local.rotation[i]) || (i < 3 && !std::isfinite(scale[i])))
        Fail(label + " has a degenerate matrix (a zero scale?)");
    }
    // TRS cannot hold shear; say so rather than bending the skeleton silently.
    if (MaxDifference(node.local.ToMatrix(), local) >
        1e-3f * std::max(1.0f, glm::length(translation)))
      scene_.warnings.push_back(label + " has a sheared matrix; the shear is dropped");
    scene_.nodes.push_back(std::move(node));
    if (parent >= 0) scene_.nodes[size_t(parent)].children.push_back(index);
    if (!nodeByName_.emplace(scene_.nodes.back().name, index).second)
      duplicateNames_.insert(scene_.nodes.back().name);
    return index;
  }

  // Depth-first over the source tree with an explicit stack (children pushed in reverse keep the
  // recursive order), so a deep legal tree never depends on the thread's stack size. `carried` is
  // the product of pivot helpers folded away above a node; `parentGlobal` is the source's global
  // transform of the parent, for moving skinned vertices into model space.
  struct PendingNode {
    const aiNode* node;
    int parent;
    glm::mat4 carried;
    glm::mat4 parentGlobal;
    int depth;
  };

  void AddNodes(const aiNode* root) {
    std::vector<PendingNode> stack{{root, -1, glm::mat4(1.0f), glm::mat4(1.0f), 0}};
    while (!stack.empty()) {
      const PendingNode pending = stack.back();
      stack.pop_back();
      VisitNode(pending, stack);
    }
  }

  void VisitNode(const PendingNode& pending, std::vector<PendingNode>& stack) {
    const aiNode* node = pending.node;
    if (pending.depth > kMaxNodeDepth)
      Fail("the node hierarchy is deeper than " + std::to_string(kMaxNodeDepth) + " levels");
    const std::string name = node->mName.C_Str();
    const glm::mat4 own = ToGlm(node->mTransformation);
    const glm::mat4 global = pending.parentGlobal * own;
    const bool animated = animated_.count(name) != 0;
    // Assimp's FBX reader splits a node with pivots into a chain of helpers above it. A helper that
    // nothing animates and that only leads to the next node folds into that node's transform.
    if (name.find(kPivotMarker) != std::string::npos && !animated && node->mNumMeshes == 0 &&
        node->mNumChildren == 1 && node->mChildren && node->mChildren[0]) {
      stack.push_back(
          {node->mChildren[0], pending.parent, pending.carried * own, global, pending.depth + 1});
      return;
    }
    int self;
    if (animated && !IsIdentity(pending.carried)) {
      // Clips replace this node's local transform, so folded pivots must stay a separate parent.
      self = AddNode(name, AddNode(name + "_pivot", pending.parent, pending.carried), own);
    } else {
      self = AddNode(name, pending.parent, pending.carried * own);
    }
    if (node->mNumMeshes > 0) {
      if (!node->mMeshes) Fail("node '" + name + "' lists meshes it does not hold");
      meshNodes_.push_back({self, node, global});
    }
    if (node->mNumChildren > 0 && !node->mChildren) Fail("node '" + name + "' has no children");
    for (unsigned c = node->mNumChildren; c-- > 0;) {
      if (!node->mChildren[c]) Fail("node '" + name + "' has a missing child");
      stack.push_back({node->mChildren[c], self, glm::mat4(1.0f), global, pending.depth + 1});
    }
  }

  int NodeNamed(const std::string& name, const std::string& user) {
    auto it = nodeByName_.find(name);
    if (it == nodeByName_.end()) return -1;
    if (duplicateNames_.count(name) && warnedDuplicates_.insert(name).second) {
      scene_.warnings.push_back(user + " refers to '" + name +
                                "', a name several nodes share; the first is used");
    }
    return it->second;
  }

  // One skin serves every skinned mesh: joints are shared bones, each with one inverse bind.
  uint32_t JointFor(int node, const glm::mat4& inverseBind) {
    if (scene_.skins.empty()) {
      scene_.skins.emplace_back();
      scene_.skins[0].name = "skin";
    }
    RawSkin& skin = scene_.skins[0];
    auto [it, added] = jointOfNode_.emplace(node, uint32_t(skin.joints.size()));
    if (added) {
      skin.joints.push_back(node);
      skin.inverseBind.push_back(inverseBind);
    } else {
      worstBindMismatch_ =
          std::max(worstBindMismatch_, MaxDifference(skin.inverseBind[it->second], inverseBind));
    }
    return it->second;
  }

  void AddMeshes() {
    for (const MeshNode& meshNode : meshNodes_) {
      const std::string nodeName = scene_.nodes[size_t(meshNode.node)].name;
      const aiNode& source = *meshNode.source;
      bool skinned = false;
      for (unsigned k = 0; k < source.mNumMeshes; ++k) {
        if (source.mMeshes[k] >= ai_.mNumMeshes || !ai_.mMeshes[source.mMeshes[k]])
          Fail("node '" + nodeName + "' refers to a missing mesh");
        skinned = skinned || ai_.mMeshes[source.mMeshes[k]]->mNumBones > 0;
      }
      RawMesh mesh;
      mesh.name = nodeName;
      for (unsigned k = 0; k < source.mNumMeshes; ++k) {
        const aiMesh& m = *ai_.mMeshes[source.mMeshes[k]];
        mesh.primitives.push_back(
            ConvertMesh(m, skinned, meshNode, "mesh '" + std::string(m.mName.C_Str()) + "'"));
      }
      scene_.nodes[size_t(meshNode.node)].mesh = int(scene_.meshes.size());
      if (skinned) scene_.nodes[size_t(meshNode.node)].skin = 0;
      scene_.meshes.push_back(std::move(mesh));
    }
    if (worstBindMismatch_ > 1e-3f) {
      scene_.warnings.push_back("meshes disagree on a shared bone's bind pose (by up to " +
                                std::to_string(worstBindMismatch_) + "); the first mesh's is used");
    }
    if (verticesOverLimit_ > 0) {
      scene_.warnings.push_back(std::to_string(verticesOverLimit_) +
                                " vertices have more than 4 bone weights; the 4 largest are kept");
    }
  }

  RawPrimitive ConvertMesh(const aiMesh& m, bool skinned, const MeshNode& meshNode,
                           const std::string& label) {
    const unsigned vertexCount = m.mNumVertices;
    if (vertexCount == 0 || !m.mVertices) Fail(label + " has no vertices");
    if (vertexCount > cf::kMaxVertices) Fail(label + " has too many vertices");
    // Skinned vertices move into model space so that every mesh shares one inverse bind per bone;
    // the offset matrices absorb the same move. Rigid meshes stay in their node's space.
    const glm::mat4 toModel = skinned ? meshNode.global : glm::mat4(1.0f);
    if (skinned && !(std::abs(glm::determinant(toModel)) > 1e-12f))
      Fail(label + " sits under a node whose transform cannot be inverted");
    const glm::mat4 fromModel = glm::inverse(toModel);
    const glm::mat3 normalMatrix = glm::transpose(glm::mat3(fromModel));

    RawPrimitive prim;
    prim.positions.resize(vertexCount);
    for (unsigned v = 0; v < vertexCount; ++v) {
      const aiVector3D& p = m.mVertices[v];
      if (!Finite(p)) Fail(label + " has a vertex position that is not finite");
      prim.positions[v] = glm::vec3(toModel * glm::vec4(p.x, p.y, p.z, 1.0f));
    }
    if (m.mNormals) {
      prim.normals.resize(vertexCount);
      for (unsigned v = 0; v < vertexCount; ++v) {
        const aiVector3D& n = m.mNormals[v];
        if (!Finite(n)) Fail(label + " has a normal that is not finite");
        glm::vec3 normal = normalMatrix * glm::vec3(n.x, n.y, n.z);
        const float length = glm::length(normal);
        prim.normals[v] = length > 0.0f ? normal / length : glm::vec3(0.0f, 1.0f, 0.0f);
      }
    }
    if (m.mTextureCoords[0]) {
      prim.uv0.resize(vertexCount);
      for (unsigned v = 0; v < vertexCount; ++v) {
        const aiVector3D& t = m.mTextureCoords[0][v];
        if (!Finite(t)) Fail(label + " has a texture coordinate that is not finite");
        prim.uv0[v] = glm::vec2(t.x, t.y);
      }
    }
    if (m.mNumFaces > 0 && !m.mFaces) Fail(label + " lists faces it does not hold");
    size_t skippedFaces = 0;
    prim.indices.reserve(size_t(m.mNumFaces) * 3);
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
      const aiFace& face = m.mFaces[f];
      if (face.mNumIndices != 3 || !face.mIndices) {
        ++skippedFaces;
        continue;
      }
      for (unsigned k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= vertexCount)
          Fail(label + " face " + std::to_string(f) + " uses vertex " +
               std::to_string(face.mIndices[k]) + " of " + std::to_string(vertexCount));
        prim.indices.push_back(face.mIndices[k]);
      }
    }
    if (prim.indices.size() > cf::kMaxIndices) Fail(label + " has too many indices");
    if (skippedFaces > 0) {
      scene_.warnings.push_back(label + " has " + std::to_string(skippedFaces) +
                                " faces that are not triangles; they are skipped");
    }
    if (m.mMaterialIndex >= scene_.materials.size())
      Fail(label + " refers to material " + std::to_string(m.mMaterialIndex) +
           ", which does not exist");
    prim.material = int(m.mMaterialIndex);
    prim.hasMorphTargets = m.mNumAnimMeshes > 0;
    if (skinned) AddWeights(m, meshNode, fromModel, label, prim);
    return prim;
  }

  void AddWeights(const aiMesh& m, const MeshNode& meshNode, const glm::mat4& fromModel,
                  const std::string& label, RawPrimitive& prim) {
    std::vector<std::vector<std::pair<float, uint32_t>>> influences(m.mNumVertices);
    if (m.mNumBones == 0) {
      // A rigid part of a skinned node follows the node itself, as a joint at its bind place.
      const uint32_t joint = JointFor(meshNode.node, fromModel);
      for (auto& list : influences) list.emplace_back(1.0f, joint);
    }
    if (m.mNumBones > 0 && !m.mBones) Fail(label + " lists bones it does not hold");
    for (unsigned b = 0; b < m.mNumBones; ++b) {
      const aiBone* bone = m.mBones[b];
      if (!bone) Fail(label + " has a missing bone");
      const std::string boneName = bone->mName.C_Str();
      const int node = NodeNamed(boneName, label);
      if (node < 0) Fail(label + " has bone '" + boneName + "' but no node of that name");
      const glm::mat4 offset = ToGlm(bone->mOffsetMatrix);
      if (!Finite(offset))
        Fail(label + " bone '" + boneName + "' has an offset that is not finite");
      const uint32_t joint = JointFor(node, offset * fromModel);
      if (bone->mNumWeights > 0 && !bone->mWeights)
        Fail(label + " bone '" + boneName + "' lists weights it does not hold");
      for (unsigned w = 0; w < bone->mNumWeights; ++w) {
        const aiVertexWeight& weight = bone->mWeights[w];
        if (weight.mVertexId >= m.mNumVertices)
          Fail(label + " bone '" + boneName + "' weights vertex " +
               std::to_string(weight.mVertexId) + " of " + std::to_string(m.mNumVertices));
        if (!std::isfinite(weight.mWeight))
          Fail(label + " bone '" + boneName + "' has a weight that is not finite");
        if (weight.mWeight > 0.0f) influences[weight.mVertexId].emplace_back(weight.mWeight, joint);
      }
    }
    std::vector<glm::uvec4> joints(m.mNumVertices, glm::uvec4(0));
    std::vector<glm::vec4> weights(m.mNumVertices, glm::vec4(0.0f));
    for (unsigned v = 0; v < m.mNumVertices; ++v) {
      const ReducedInfluences reduced = ReduceInfluences(influences[v]);
      if (reduced.truncated) ++verticesOverLimit_;
      if (reduced.count == 0) continue;  // unweighted: the processor binds it to the first joint
      joints[v] = reduced.joints;
      weights[v] = reduced.weights;
    }
    prim.jointSets.push_back(std::move(joints));
    prim.weightSets.push_back(std::move(weights));
  }

  template <typename Key, typename Convert>
  void AddChannel(RawClip& clip, int node, engine::TrackTarget target, const Key* keys,
                  unsigned count, double ticksPerSecond, const std::string& label,
                  Convert convert) {
    if (count == 0) return;
    if (!keys) Fail(label + " lists keys it does not hold");
    if (count > cf::kMaxKeysPerTrack) Fail(label + " has too many keys");
    RawChannel channel;
    channel.node = node;
    channel.target = target;
    channel.interpolation = engine::Interpolation::kLinear;  // Assimp keeps no other kind
    channel.times.resize(count);
    channel.values.resize(count);
    for (unsigned k = 0; k < count; ++k) {
      const double seconds = keys[k].mTime / ticksPerSecond;
      if (!std::isfinite(seconds)) Fail(label + " has a key time that is not finite");
      channel.times[k] = float(seconds);
      if (k > 0 && channel.times[k] < channel.times[k - 1])
        Fail(label + " key times are not in increasing order");
      channel.values[k] = convert(keys[k].mValue);
      for (int c = 0; c < 4; ++c) {
        if (!std::isfinite(channel.values[k][c])) Fail(label + " has a value that is not finite");
      }
    }
    clip.channels.push_back(std::move(channel));
  }

  void AddClips() {
    bool warnedTicks = false;
    for (unsigned a = 0; a < ai_.mNumAnimations; ++a) {
      const aiAnimation& source = *ai_.mAnimations[a];
      RawClip clip;
      clip.name = source.mName.C_Str();
      const std::string label =
          "clip " + std::to_string(a) + (clip.name.empty() ? "" : " ('" + clip.name + "')");
      // Key times are in ticks; files that name no rate get Assimp's usual fallback.
      double ticksPerSecond = source.mTicksPerSecond;
      if (!(ticksPerSecond > 0.0) || !std::isfinite(ticksPerSecond)) {
        ticksPerSecond = kFallbackTicksPerSecond;
        if (!warnedTicks) {
          scene_.warnings.push_back(label + " names no ticks per second; 25 are assumed");
          warnedTicks = true;
        }
      }
      for (unsigned c = 0; c < source.mNumChannels; ++c) {
        const aiNodeAnim& channel = *source.mChannels[c];
        const std::string nodeName = channel.mNodeName.C_Str();
        const std::string channelLabel = label + " channel '" + nodeName + "'";
        const int node = NodeNamed(nodeName, channelLabel);
        if (node < 0) {
          scene_.warnings.push_back(channelLabel + " animates a node that does not exist; skipped");
          continue;
        }
        auto vector = [](const aiVector3D& v) { return glm::vec4(v.x, v.y, v.z, 0.0f); };
        AddChannel(clip, node, engine::TrackTarget::kTranslation, channel.mPositionKeys,
                   channel.mNumPositionKeys, ticksPerSecond, channelLabel + " translation", vector);
        AddChannel(clip, node, engine::TrackTarget::kRotation, channel.mRotationKeys,
                   channel.mNumRotationKeys, ticksPerSecond, channelLabel + " rotation",
                   [](const aiQuaternion& q) { return glm::vec4(q.x, q.y, q.z, q.w); });
        AddChannel(clip, node, engine::TrackTarget::kScale, channel.mScalingKeys,
                   channel.mNumScalingKeys, ticksPerSecond, channelLabel + " scale", vector);
      }
      if (source.mNumMeshChannels > 0 || source.mNumMorphMeshChannels > 0)
        scene_.warnings.push_back(label + " animates mesh shapes; that part is ignored");
      // The runtime plays clips from time 0; a clip that starts before it is moved to start there.
      float earliest = 0.0f;
      for (const RawChannel& channel : clip.channels)
        earliest = std::min(earliest, channel.times[0]);
      if (earliest < 0.0f) {
        for (RawChannel& channel : clip.channels) {
          for (float& t : channel.times) t -= earliest;
        }
        scene_.warnings.push_back(label + " starts before time 0; it is shifted to start at 0");
      }
      scene_.clips.push_back(std::move(clip));
    }
  }

  void AddMaterials() {
    for (unsigned i = 0; i < ai_.mNumMaterials; ++i) {
      const aiMaterial* source = ai_.mMaterials[i];
      if (!source) Fail("material " + std::to_string(i) + " is missing");
      RawMaterial material;
      material.name = source->GetName().C_Str();
      if (material.name.empty()) material.name = "material" + std::to_string(i);
      aiColor4D color(1.0f, 1.0f, 1.0f, 1.0f);
      float metallic = 0.0f, roughness = 1.0f, opacity = 1.0f, shininess = 0.0f, strength = 1.0f;
      const bool pbr = source->Get(AI_MATKEY_METALLIC_FACTOR, metallic) == AI_SUCCESS;
      if (!(pbr && source->Get(AI_MATKEY_BASE_COLOR, color) == AI_SUCCESS))
        source->Get(AI_MATKEY_COLOR_DIFFUSE, color);
      material.baseColor = glm::vec4(color.r, color.g, color.b, color.a);
      if (source->Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS) material.baseColor.a = opacity;
      if (pbr) {
        // glTF read through Assimp: the same metal/roughness values the glTF importer keeps.
        material.metallic = metallic;
        if (source->Get(AI_MATKEY_ROUGHNESS_FACTOR, roughness) == AI_SUCCESS)
          material.roughness = roughness;
      } else {
        // Phong sources (X, FBX, Collada) carry specular colour and power directly. Roughness is
        // chosen so that the processor's power formula gives back the authored shininess.
        material.metallic = 0.0f;
        aiColor3D specular(0.25f, 0.25f, 0.25f);
        source->Get(AI_MATKEY_COLOR_SPECULAR, specular);
        source->Get(AI_MATKEY_SHININESS_STRENGTH, strength);
        material.hasSpecular = true;
        material.specularColor = glm::vec3(specular.r, specular.g, specular.b);
        material.specularFactor = std::isfinite(strength) ? strength : 1.0f;
        if (source->Get(AI_MATKEY_SHININESS, shininess) == AI_SUCCESS && shininess > 0.0f &&
            std::isfinite(shininess))
          material.roughness = float(std::pow(2.0 / (double(shininess) + 2.0), 0.25));
      }
      for (int c = 0; c < 4; ++c) {
        if (!std::isfinite(material.baseColor[c])) material.baseColor[c] = 1.0f;
      }
      aiString texture;
      if (source->GetTexture(aiTextureType_BASE_COLOR, 0, &texture) == AI_SUCCESS ||
          source->GetTexture(aiTextureType_DIFFUSE, 0, &texture) == AI_SUCCESS) {
        material.baseColorImage = ImageFor(texture.C_Str(), material.name);
        aiUVTransform transform;
        if (source->Get(AI_MATKEY_UVTRANSFORM(aiTextureType_DIFFUSE, 0), transform) == AI_SUCCESS &&
            std::isfinite(transform.mScaling.x) && std::isfinite(transform.mScaling.y))
          material.uvScale = glm::vec2(transform.mScaling.x, transform.mScaling.y);
      }
      scene_.materials.push_back(material);
    }
  }

  // Decodes an image file's bytes; on failure `problem` says why.
  static bool DecodeFile(const uint8_t* bytes, size_t size, RawImage& image, std::string* problem) {
    *problem = engine::DecodeImageFile(bytes, size, image.width, image.height, image.rgba);
    return problem->empty();
  }

  bool DecodeEmbedded(const aiTexture& texture, RawImage& image, std::string* problem) {
    *problem = "it holds no data";
    if (!texture.pcData) return false;
    if (texture.mHeight == 0) {  // a compressed file (PNG, JPEG, ...) of mWidth bytes
      return DecodeFile(reinterpret_cast<const uint8_t*>(texture.pcData), texture.mWidth, image,
                        problem);
    }
    if (texture.mWidth > cf::kMaxTextureSize || texture.mHeight > cf::kMaxTextureSize) {
      *problem = "its " + std::to_string(texture.mWidth) + "x" + std::to_string(texture.mHeight) +
                 " texels are past the texture limits";
      return false;
    }
    image.width = texture.mWidth;
    image.height = texture.mHeight;
    const size_t texels = size_t(texture.mWidth) * texture.mHeight;
    image.rgba.resize(texels * 4);
    for (size_t t = 0; t < texels; ++t) {  // Assimp's texels are BGRA
      const aiTexel& texel = texture.pcData[t];
      uint8_t* out = &image.rgba[t * 4];
      out[0] = texel.r;
      out[1] = texel.g;
      out[2] = texel.b;
      out[3] = texel.a;
    }
    return true;
  }

  bool LoadExternal(const std::string& reference, RawImage& image, std::string* tried) {
    namespace fs = std::filesystem;
    const fs::path folder = fs::path(path_).parent_path();
    std::string slashed = reference;
    std::replace(slashed.begin(), slashed.end(), '\\', '/');  // paths written on Windows
    std::vector<fs::path> candidates;
    const fs::path given(slashed);
    candidates.push_back(given.is_absolute() ? given : folder / given);
    if (given.has_filename()) candidates.push_back(folder / given.filename());
    for (const fs::path& candidate : candidates) {
      std::error_code ec;
      if (!fs::is_regular_file(candidate, ec)) continue;
      std::ifstream in(candidate, std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)),
                              std::istreambuf_iterator<char>());
      std::string problem;
      if (DecodeFile(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), image, &problem))
        return true;
      *tried = "the file " + candidate.string() + " cannot be decoded: " + problem;
      return false;
    }
    *tried = "no file was found at " + candidates.front().string();
    return false;
  }

  int ImageFor(const std::string& reference, const std::string& materialName) {
    auto cached = imageOfReference_.find(reference);
    if (cached != imageOfReference_.end()) return cached->second;
    RawImage image;
    image.name = reference;
    bool loaded = false;
    std::string where;
    if (const aiTexture* embedded = ai_.GetEmbeddedTexture(reference.c_str())) {
      std::string problem;
      loaded = DecodeEmbedded(*embedded, image, &problem);
      where = "the file's embedded image cannot be decoded: " + problem;
    } else if (!reference.empty() && reference[0] == '*') {
      where = "the file holds no such embedded image";
    } else {
      loaded = LoadExternal(reference, image, &where);
    }
    int index = -1;
    if (loaded) {
      index = int(scene_.images.size());
      scene_.images.push_back(std::move(image));
    } else {
      scene_.warnings.push_back("MISSING TEXTURE: material '" + materialName + "' uses '" +
                                reference + "', but " + where +
                                "; the material renders untextured");
    }
    imageOfReference_.emplace(reference, index);
    return index;
  }

  // FBX stores its unit in centimetres per unit; the rest of the pipeline works in metres.
  void ApplyUnitScale() {
    if (!ai_.mMetaData || scene_.roots.empty()) return;
    float unit = 0.0f;
    double unitDouble = 0.0;
    if (ai_.mMetaData->Get("UnitScaleFactor", unit)) {
    } else if (ai_.mMetaData->Get("UnitScaleFactor", unitDouble)) {
      unit = float(unitDouble);
    } else {
      return;
    }
    if (!(unit > 0.0f) || !std::isfinite(unit)) {
      scene_.warnings.push_back("the file's unit scale is not usable; it is ignored");
      return;
    }
    const float toMetres = unit * 0.01f;
    if (std::abs(toMetres - 1.0f) < 1e-6f) return;
    for (int root : scene_.roots) {
      RawNode& node = scene_.nodes[size_t(root)];
      if (animated_.count(node.name)) {
        scene_.warnings.push_back("root node '" + node.name +
                                  "' is animated, so the unit scale cannot be applied to it");
        continue;
      }
      // Scaling a TRS from the left scales its translation and its scale alike.
      node.local.translation *= toMetres;
      node.local.scale *= toMetres;
    }
  }

  const aiScene& ai_;
  const std::string& path_;
  RawScene& scene_;
  std::set<std::string> animated_;
  std::unordered_map<std::string, int> nodeByName_;
  std::set<std::string> duplicateNames_;
  std::set<std::string> warnedDuplicates_;
  std::vector<MeshNode> meshNodes_;
  std::unordered_map<int, uint32_t> jointOfNode_;
  std::map<std::string, int> imageOfReference_;
  float worstBindMismatch_ = 0.0f;
  size_t verticesOverLimit_ = 0;
};

}  // namespace

RawScene ImportWithAssimp(const std::string& path) {
  return ImportWithAssimp(path, {});
}

namespace {

// Reads the file with Assimp as every import does; the scene belongs to `importer`.
const aiScene* ReadWithAssimp(Assimp::Importer& importer, const std::string& path,
                              const AssimpImportOptions& options) {
  // Evaluate FBX pivots into plain transforms wherever Assimp can; the rest are folded below.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, options.keepFbxPivotHelpers);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const unsigned flags = aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                         aiProcess_SortByPType | aiProcess_JoinIdenticalVertices |
                         aiProcess_FlipUVs;
  try {
    return importer.ReadFile(path, flags);
  } catch (const std::exception& e) {
    throw ContentError(path, std::string("not a readable model: ") + e.what());
  }
}

RawScene ImportInThisProcess(const std::string& path, const AssimpImportOptions& options) {
  Assimp::Importer importer;
  const aiScene* ai = ReadWithAssimp(importer, path, options);
  if (!ai) {
    std::string error = importer.GetErrorString();
    while (!error.empty() && (error.back() == '\n' || error.back() == ' ')) error.pop_back();
    // Assimp quotes the text it could not read, which on hostile input can be the whole file.
    constexpr size_t kMaxErrorLength = 300;
    if (error.size() > kMaxErrorLength) {
      error = error.substr(0, kMaxErrorLength) + "... (" +
              std::to_string(error.size() - kMaxErrorLength) + " more characters)";
    }
    throw ContentError(path, "not a readable model: " + (error.empty() ? "unknown error" : error));
  }
  if ((ai->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || ai->mNumMeshes == 0)
    throw ContentError(path, "the file holds no triangle meshes");
  RawScene scene;
  scene.sourcePath = path;
  SceneBuilder(*ai, path, scene).Build();
  return scene;
}

}  // namespace

RawScene ImportWithAssimp(const std::string& path, const AssimpImportOptions& options) {
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw ContentError(path, "cannot open the file");
  }
  CheckSourceFileNesting(path);
  if (!options.isolate) return ImportInThisProcess(path, options);
  const std::vector<uint8_t> bytes = RunInChildProcess(
      path, options.limits, [&] { return EncodeRawScene(ImportInThisProcess(path, options)); });
  return DecodeRawScene(bytes.data(), bytes.size(), path);
}

bool AssimpSurvives(const std::string& path, const AssimpImportOptions& options) {
  try {
    CheckSourceFileNesting(path);
  } catch (const ContentError&) {
    return true;  // refused before Assimp would see it
  }
  try {
    RunInChildProcess(path, options.limits, [&] {
      Assimp::Importer importer;
      ReadWithAssimp(importer, path, options);
      return std::vector<uint8_t>();
    });
    return true;
  } catch (const ContentError&) {
    return false;
  }
}

}  // namespace pipeline
