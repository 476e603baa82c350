#include "tools/pipeline/animated_model_processor.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "engine/content/content_error.h"
#include "engine/content/content_format.h"
#include "engine/content/keyframe_list.h"
#include "engine/content/palette_limit.h"
#include "tools/pipeline/influence_reduction.h"
#include "tools/pipeline/mesh_writer.h"

namespace pipeline {

using engine::AnimatedModelData;
using engine::ModelData;

void AnimatedModelProcessor::Fail(const std::string& problem) const {
  throw engine::ContentError(scene_.sourcePath, problem);
}

engine::ModelData AnimatedModelProcessor::Process() {
  ModelData model;
  engine::RawAnimatedModel skeleton;
  ExtractSkeletonAndAnimations(skeleton);
  // Checked once, here, as it becomes the read-only runtime form; a failure names the source.
  model.skeleton = engine::AnimatedModelData::Build(std::move(skeleton), scene_.sourcePath);
  textureOfImage_.assign(scene_.images.size(), -1);
  for (const RawMaterial& material : scene_.materials) {
    model.materials.push_back(ConvertMaterial(material, model));
  }
  ProcessMeshes(model);
  const std::string unwritable = MeshWriter::Unwritable(model);
  if (!unwritable.empty()) Fail(unwritable);
  ComputeBounds(model);
  if (keyTolerance_ > 0.0f) {
    const KeyReductionCounts reduced = ReduceKeys(model, keyTolerance_ * ModelSize(model));
    for (const std::string& clip : reduced.clipsKeptWhole) {
      warnings_.push_back("clip '" + clip +
                          "' keeps every key: checking a reduction of a model's clips this long "
                          "is past the pipeline's bound");
    }
  }
  if (model.indices.empty()) {
    const size_t nodes = scene_.nodes.size(), clips = scene_.clips.size();
    warnings_.push_back("the model has nothing to draw: no mesh with triangles (" +
                        std::to_string(nodes) + (nodes == 1 ? " node, " : " nodes, ") +
                        std::to_string(clips) + (clips == 1 ? " clip" : " clips") +
                        "); it compiles empty");
  }
  return model;
}

void AnimatedModelProcessor::ExtractSkeletonAndAnimations(engine::RawAnimatedModel& skeleton) {
  const size_t nodeCount = scene_.nodes.size();
  sceneOrder_.clear();
  std::vector<int> stack(scene_.roots.rbegin(), scene_.roots.rend());
  while (!stack.empty()) {
    int node = stack.back();
    stack.pop_back();
    sceneOrder_.push_back(node);
    const std::vector<int>& children = scene_.nodes[size_t(node)].children;
    stack.insert(stack.end(), children.rbegin(), children.rend());
  }

  std::vector<char> needed(nodeCount, 0), isJoint(nodeCount, 0);
  std::vector<const glm::mat4*> inverseBind(nodeCount, nullptr);
  for (const RawSkin& skin : scene_.skins) {
    for (size_t j = 0; j < skin.joints.size(); ++j) {
      size_t node = size_t(skin.joints[j]);
      // Two skins may share a joint only if they agree on its bind pose.
      if (inverseBind[node] && *inverseBind[node] != skin.inverseBind[j]) {
        Fail("node '" + scene_.nodes[node].name +
             "' is a joint of several skins with different inverse bind matrices");
      }
      needed[node] = isJoint[node] = 1;
      inverseBind[node] = &skin.inverseBind[j];
    }
  }
  for (int node : sceneOrder_) {
    const RawNode& n = scene_.nodes[size_t(node)];
    if (n.mesh >= 0 && n.skin < 0) needed[size_t(node)] = 1;  // rigid mesh: follows its node
  }
  for (size_t node = 0; node < nodeCount; ++node) {
    if (!needed[node]) continue;
    for (int up = scene_.nodes[node].parent; up != -1 && !needed[size_t(up)];
         up = scene_.nodes[size_t(up)].parent) {
      needed[size_t(up)] = 1;
    }
  }

  boneOfNode_.assign(nodeCount, -1);
  for (int node : sceneOrder_) {
    if (!needed[size_t(node)]) continue;
    const RawNode& n = scene_.nodes[size_t(node)];
    if (skeleton.BoneCount() >= size_t(engine::kMaxPaletteBones)) {
      Fail("the model has more than " + std::to_string(engine::kMaxPaletteBones) +
           " bones, the palette limit");
    }
    boneOfNode_[size_t(node)] = int(skeleton.BoneCount());
    skeleton.boneNames.push_back(n.name);
    skeleton.bonesParent.push_back(n.parent == -1 ? engine::kNoParent
                                                  : boneOfNode_[size_t(n.parent)]);
    skeleton.bonesIsJoint.push_back(uint8_t(isJoint[size_t(node)]));
    skeleton.bonesBindPose.push_back(n.local);
    skeleton.bonesInverseBindPose.push_back(inverseBind[size_t(node)] ? *inverseBind[size_t(node)]
                                                                      : glm::mat4(1.0f));
  }
  for (size_t node = 0; node < nodeCount; ++node) {
    if (isJoint[node] && boneOfNode_[node] < 0) {
      Fail("skin joint '" + scene_.nodes[node].name + "' is not in the scene");
    }
  }
  ExtractAnimations(skeleton);
}

namespace {

// A track whose keys all hold the same value (with flat tangents, for cubic splines) poses the
// same at every time; it is kept as its first key alone, so the file stores one value.
void CollapseConstantTracks(engine::AnimationData& clip) {
  engine::AnimationData collapsed;
  bool any = false;
  for (const engine::AnimationTrack& track : clip.tracks) {
    const size_t per = track.ValuesPerKey(), keys = track.KeyCount();
    const float* times = clip.Times(track);
    const glm::vec4* values = clip.Values(track);
    const size_t at = per == 3 ? 1 : 0;
    bool constant = keys > 1;
    for (size_t k = 0; k < keys && constant; ++k) {
      constant = values[k * per + at] == values[at];
      if (per == 3)
        constant =
            constant && values[k * 3] == glm::vec4(0.0f) && values[k * 3 + 2] == glm::vec4(0.0f);
    }
    any = any || constant;
    const size_t kept = constant ? 1 : keys;
    engine::AddTrack(collapsed, track.bone, track.target, track.interpolation,
                     std::vector<float>(times, times + kept),
                     std::vector<glm::vec4>(values, values + kept * per));
  }
  if (!any) return;
  clip.tracks = std::move(collapsed.tracks);
  clip.keyTimes = std::move(collapsed.keyTimes);
  clip.keyValues = std::move(collapsed.keyValues);
}

}  // namespace

void AnimatedModelProcessor::ExtractAnimations(engine::RawAnimatedModel& skeleton) {
  for (size_t c = 0; c < scene_.clips.size(); ++c) {
    const RawClip& raw = scene_.clips[c];
    engine::AnimationData clip;
    clip.name = raw.name.empty() ? "clip" + std::to_string(c) : raw.name;
    bool warnedOutside = false;
    for (const RawChannel& channel : raw.channels) {
      int bone = boneOfNode_[size_t(channel.node)];
      if (bone < 0) {
        if (!warnedOutside) {
          warnings_.push_back("clip '" + clip.name + "' animates node '" +
                              scene_.nodes[size_t(channel.node)].name +
                              "', which is not part of the skeleton; those channels are ignored");
          warnedOutside = true;
        }
        continue;
      }
      engine::AddTrack(clip, uint32_t(bone), channel.target, channel.interpolation, channel.times,
                       channel.values);
    }
    std::stable_sort(clip.tracks.begin(), clip.tracks.end(), [](const auto& a, const auto& b) {
      return a.bone != b.bone ? a.bone < b.bone : a.target < b.target;
    });
    auto duplicate = std::unique(
        clip.tracks.begin(), clip.tracks.end(),
        [](const auto& a, const auto& b) { return a.bone == b.bone && a.target == b.target; });
    if (duplicate != clip.tracks.end()) {
      warnings_.push_back("clip '" + clip.name +
                          "' animates a channel twice; the first one is kept");
      clip.tracks.erase(duplicate, clip.tracks.end());
    }
    for (const engine::AnimationTrack& track : clip.tracks)
      clip.duration = std::max(clip.duration, clip.Times(track)[track.KeyCount() - 1]);
    // A clip that never leaves time 0 is a single pose (X files ship bind-pose clips like that):
    // it is kept, plays as a still pose, and the author hears about it. A clip with no usable
    // tracks at all is kept as an empty entry (its channels were reported above).
    if (!clip.tracks.empty() && !(clip.duration > 0.0f)) {
      warnings_.push_back("clip '" + clip.name +
                          "' has zero length: every key is at time 0; it plays as a still pose");
    }
    size_t keyTimes = 0;
    for (const engine::AnimationTrack& track : clip.tracks) keyTimes += track.KeyCount();
    if (keyTimes > engine::content_format::kMaxKeyframesPerClip) {
      Fail("clip '" + clip.name + "' has " + std::to_string(keyTimes) +
           " keys, more than the limit of " +
           std::to_string(engine::content_format::kMaxKeyframesPerClip));
    }

    CollapseConstantTracks(clip);
    // The chapter's keyframes: each animated bone's full local pose at each of its key times.
    engine::BuildKeyframes(clip, skeleton.bonesBindPose);
    skeleton.animations.push_back(std::move(clip));
  }
}

engine::MaterialData AnimatedModelProcessor::ConvertMaterial(const RawMaterial& raw,
                                                             ModelData& model) {
  engine::MaterialData material;
  material.name = raw.name;
  material.diffuseColor = raw.baseColor;
  material.uvTile = raw.uvScale;
  if (raw.baseColorImage >= 0 && size_t(raw.baseColorImage) < scene_.images.size()) {
    int& texture = textureOfImage_[size_t(raw.baseColorImage)];
    if (texture < 0) {
      const RawImage& image = scene_.images[size_t(raw.baseColorImage)];
      texture = int(model.textures.size());
      // A stand-in checker says so in its name, so `contentc dump` shows the problem too.
      const std::string name = image.isPlaceholder ? "missing: " + image.name : image.name;
      model.textures.push_back({name, image.width, image.height, image.rgba, image.encoded});
    }
    material.texture = texture;
  }
  // Phong needs a specular colour and power. Use KHR_materials_specular when authored; otherwise
  // derive them from metal/roughness: metals tint their highlight, rough surfaces spread and dim
  // it.
  const float roughness = std::clamp(raw.roughness, 0.0f, 1.0f);
  const float metallic = std::clamp(raw.metallic, 0.0f, 1.0f);
  if (raw.hasSpecular) {
    material.specularColor = raw.specularColor * raw.specularFactor;
  } else {
    glm::vec3 tint = glm::mix(glm::vec3(0.25f), glm::vec3(raw.baseColor), metallic);
    material.specularColor = tint * (1.0f - 0.75f * roughness);
  }
  const float alpha = std::max(roughness * roughness, 0.03f);
  material.specularPower = std::clamp(2.0f / (alpha * alpha) - 2.0f, 2.0f, 256.0f);
  return material;
}

uint32_t AnimatedModelProcessor::DefaultMaterial(ModelData& model) {
  if (defaultMaterial_ < 0) {
    defaultMaterial_ = int(model.materials.size());
    engine::MaterialData material;
    material.name = "default";
    model.materials.push_back(material);
  }
  return uint32_t(defaultMaterial_);
}

namespace {

// Area-weighted vertex normals. The sums are doubles: the cross product of two edges of a model
// that fits a float can still overflow one.
std::vector<glm::vec3> ComputeNormals(const RawPrimitive& p) {
  std::vector<glm::dvec3> sums(p.positions.size(), glm::dvec3(0.0));
  for (size_t i = 0; i + 2 < p.indices.size(); i += 3) {
    uint32_t a = p.indices[i], b = p.indices[i + 1], c = p.indices[i + 2];
    const glm::dvec3 origin(p.positions[a]);
    const glm::dvec3 n =
        glm::cross(glm::dvec3(p.positions[b]) - origin, glm::dvec3(p.positions[c]) - origin);
    sums[a] += n;
    sums[b] += n;
    sums[c] += n;
  }
  std::vector<glm::vec3> normals(sums.size());
  for (size_t v = 0; v < sums.size(); ++v) {
    const double length = glm::length(sums[v]);
    normals[v] = length > 0.0 ? glm::vec3(sums[v] / length) : glm::vec3(0.0f, 1.0f, 0.0f);
  }
  return normals;
}

}  // namespace

void AnimatedModelProcessor::ProcessMeshes(ModelData& model) {
  namespace cf = engine::content_format;
  for (int nodeIndex : sceneOrder_) {
    const RawNode& node = scene_.nodes[size_t(nodeIndex)];
    if (node.mesh < 0) continue;
    const RawMesh& mesh = scene_.meshes[size_t(node.mesh)];
    const RawSkin* skin = node.skin >= 0 ? &scene_.skins[size_t(node.skin)] : nullptr;
    engine::MeshData meshData;
    meshData.name = node.name;
    meshData.firstPart = uint32_t(model.parts.size());
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      const RawPrimitive& prim = mesh.primitives[p];
      const std::string label = "mesh '" + mesh.name + "' primitive " + std::to_string(p);
      if (model.vertices.size() + prim.positions.size() > cf::kMaxVertices ||
          model.indices.size() + prim.indices.size() > cf::kMaxIndices) {
        Fail("the model has too many vertices or indices");
      }
      if (prim.hasMorphTargets) warnings_.push_back(label + " has morph targets; they are ignored");
      engine::MeshPart part;
      part.firstIndex = uint32_t(model.indices.size());
      part.indexCount = uint32_t(prim.indices.size());
      part.firstVertex = uint32_t(model.vertices.size());
      part.vertexCount = uint32_t(prim.positions.size());
      part.material = prim.material >= 0 ? uint32_t(prim.material) : DefaultMaterial(model);
      model.indices.insert(model.indices.end(), prim.indices.begin(), prim.indices.end());

      const bool skinned = skin && !prim.jointSets.empty();
      if (skin && !skinned)
        warnings_.push_back(label + " is skinned but has no joints; it follows the first joint");
      if (prim.jointSets.size() > 1 && skinned) {
        warnings_.push_back(label +
                            " has more than 4 influences per vertex; the 4 largest are kept");
      }
      const uint16_t fixedBone =
          uint16_t(skin ? boneOfNode_[size_t(skin->joints[0])] : boneOfNode_[size_t(nodeIndex)]);
      std::vector<glm::vec3> computedNormals;
      if (prim.normals.empty()) computedNormals = ComputeNormals(prim);
      const std::vector<glm::vec3>& normals = prim.normals.empty() ? computedNormals : prim.normals;
      bool warnedEmpty = false;
      std::vector<std::pair<float, uint32_t>> influences;  // weight, skin joint
      for (size_t v = 0; v < prim.positions.size(); ++v) {
        engine::SkinnedVertex vertex;
        vertex.position = prim.positions[v];
        vertex.normal = normals[v];
        if (!prim.uv0.empty()) vertex.uv = prim.uv0[v];
        vertex.joints[0] = fixedBone;
        vertex.weights = glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);
        if (skinned) {
          influences.clear();
          for (size_t set = 0; set < prim.jointSets.size(); ++set) {
            for (int k = 0; k < 4; ++k) {
              float w = prim.weightSets[set][v][k];
              uint32_t joint = prim.jointSets[set][v][k];
              if (!(w > 0.0f)) continue;
              if (joint >= skin->joints.size()) {
                Fail(label + " vertex " + std::to_string(v) + " uses joint " +
                     std::to_string(joint) + " but the skin has " +
                     std::to_string(skin->joints.size()));
              }
              auto same = std::find_if(influences.begin(), influences.end(),
                                       [&](auto& i) { return i.second == joint; });
              if (same != influences.end()) {
                same->first += w;
              } else {
                influences.emplace_back(w, joint);
              }
            }
          }
          const ReducedInfluences reduced = ReduceInfluences(influences);
          if (reduced.count == 0) {
            if (!warnedEmpty)
              warnings_.push_back(label +
                                  " has vertices without weights; they follow the first joint");
            warnedEmpty = true;
          } else {
            vertex.weights = reduced.weights;
            for (size_t k = 0; k < reduced.count; ++k) {
              vertex.joints[k] =
                  uint16_t(boneOfNode_[size_t(skin->joints[reduced.joints[int(k)]])]);
            }
          }
        }
        model.vertices.push_back(vertex);
      }
      OptimizePartOrder(model, part, vertexOrder_);
      model.parts.push_back(part);
    }
    meshData.partCount = uint32_t(model.parts.size()) - meshData.firstPart;
    model.meshes.push_back(std::move(meshData));
  }
}

void AnimatedModelProcessor::ComputeBounds(ModelData& model) const {
  const AnimatedModelData& s = model.skeleton;
  std::vector<glm::mat4> palette(s.BoneCount());
  std::vector<glm::mat4> absolute(s.BoneCount());
  for (size_t i = 0; i < s.BoneCount(); ++i) {
    glm::mat4 local = s.BonesBindPose()[i].ToMatrix();
    absolute[i] = s.BonesParent()[i] == engine::kNoParent
                      ? local
                      : absolute[size_t(s.BonesParent()[i])] * local;
    palette[i] = absolute[i] * s.BonesInverseBindPose()[i];
  }
  bool first = true;
  for (const engine::SkinnedVertex& v : model.vertices) {
    glm::vec4 p(0.0f);
    for (int k = 0; k < 4; ++k) {
      if (v.weights[k] != 0.0f)
        p += v.weights[k] * (palette[v.joints[k]] * glm::vec4(v.position, 1.0f));
    }
    const glm::vec3 q(p);
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
      Fail("the bind pose places vertices beyond what a float can hold");
    model.boundsMin = first ? q : glm::min(model.boundsMin, q);
    model.boundsMax = first ? q : glm::max(model.boundsMax, q);
    first = false;
  }
  // The model's size scales every tolerance downstream, so it has to be a number.
  const glm::vec3 extent = model.boundsMax - model.boundsMin;
  if (!std::isfinite(extent.x) || !std::isfinite(extent.y) || !std::isfinite(extent.z))
    Fail("the bind pose places vertices beyond what a float can hold");
}

}  // namespace pipeline
