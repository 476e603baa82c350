#pragma once
// RawScene: the importer's editable picture of a source model, before any processing.
//
// It mirrors the glTF document closely but with every accessor already decoded into plain vectors:
// a node tree (parent index and children per node, local TRS), meshes made of primitives with
// their vertex streams, skins (joint nodes and inverse bind matrices), clips made of channels, and
// materials with their images decoded to RGBA8 (PNG and JPEG files also kept as they were). Indices
// between these arrays are glTF indices and have been range-checked by the importer. Tests and
// tools may edit it freely before processing.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/content/animation_track.h"
#include "engine/content/bone_transform.h"

namespace pipeline {

struct RawNode {
  std::string name;
  int parent = -1;
  std::vector<int> children;
  engine::BoneTransform local;
  int mesh = -1;
  int skin = -1;
};

struct RawPrimitive {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  // empty when the source has none
  std::vector<glm::vec2> uv0;      // empty when the source has none
  // One entry per JOINTS_n/WEIGHTS_n pair; each holds one uvec4/vec4 per vertex.
  std::vector<std::vector<glm::uvec4>> jointSets;
  std::vector<std::vector<glm::vec4>> weightSets;
  std::vector<uint32_t> indices;  // triangle list; generated when the source has none
  int material = -1;
  bool hasMorphTargets = false;
};

struct RawMesh {
  std::string name;
  std::vector<RawPrimitive> primitives;
};

struct RawSkin {
  std::string name;
  std::vector<int> joints;             // node indices
  std::vector<glm::mat4> inverseBind;  // one per joint; identity when the source has none
};

struct RawChannel {
  int node = -1;
  engine::TrackTarget target = engine::TrackTarget::kTranslation;
  engine::Interpolation interpolation = engine::Interpolation::kLinear;
  std::vector<float> times;
  std::vector<glm::vec4> values;  // as in engine::AnimationTrack
};

struct RawClip {
  std::string name;  // may be empty
  std::vector<RawChannel> channels;
};

struct RawImage {
  std::string name;
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> rgba;
  std::vector<uint8_t> encoded;  // the source's PNG or JPEG file, kept as is; empty for others
  bool isPlaceholder = false;    // a checker standing in for a missing or undecodable image
};

struct RawMaterial {
  std::string name;
  glm::vec4 baseColor{1.0f};
  int baseColorImage = -1;  // index into RawScene::images
  glm::vec2 uvScale{1.0f};  // KHR_texture_transform scale on the base colour texture
  float metallic = 1.0f;
  float roughness = 1.0f;
  bool hasSpecular = false;  // KHR_materials_specular present
  glm::vec3 specularColor{1.0f};
  float specularFactor = 1.0f;
};

struct RawScene {
  std::string sourcePath;
  std::vector<RawNode> nodes;
  std::vector<int> roots;  // the scene's root nodes, in order
  std::vector<RawMesh> meshes;
  std::vector<RawSkin> skins;
  std::vector<RawClip> clips;
  std::vector<RawMaterial> materials;
  std::vector<RawImage> images;
  std::vector<std::string> warnings;
};

}  // namespace pipeline
