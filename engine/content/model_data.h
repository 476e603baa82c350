#pragma once
// ModelData: everything a compiled model file holds, ready for upload and animation.
//
// Layout: one shared vertex array and one shared 32-bit index array. Each MeshData is one source
// mesh node and owns a run of MeshParts (one per glTF primitive); a part's indices are relative to
// its firstVertex. Parts follow the source file's order (mesh nodes in depth-first scene order,
// primitives in order); within a part the pipeline puts the vertices in the order its triangles
// first use them, unless asked to keep the source's accessor order (tools/pipeline/mesh_order.h).
// Every vertex has four bone indices and four weights that sum to 1. A model without a skin
// still has a skeleton: one bone per mesh node, with its vertices bound to it at weight 1.
// `importer` names the pipeline importer that read the source, for tools; the runtime ignores it.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/content/animated_model_data.h"
#include "engine/content/light_material.h"

namespace engine {

struct SkinnedVertex {
  glm::vec3 position{0.0f};  // bind pose, model space
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  glm::vec2 uv{0.0f};
  uint16_t joints[4] = {0, 0, 0, 0};  // bone indices
  glm::vec4 weights{1.0f, 0.0f, 0.0f, 0.0f};
};

struct MeshPart {
  uint32_t firstIndex = 0;
  uint32_t indexCount = 0;
  uint32_t firstVertex = 0;
  uint32_t vertexCount = 0;
  uint32_t material = 0;  // index into ModelData::materials
};

struct MeshData {
  std::string name;
  uint32_t firstPart = 0;
  uint32_t partCount = 0;
};

// The chapter's LightMaterial plus the diffuse texture of its effect.
struct MaterialData : LightMaterial {
  std::string name;
  int32_t texture = -1;  // index into ModelData::textures, or -1 for none
  glm::vec2 uvTile{1.0f};
};

// A texture: decoded RGBA8 pixels, top row first, and the image file they came from.
// `encoded` is the PNG or JPEG stored in the .model (empty for textures built in memory; the writer
// then PNG-encodes `rgba`). Readers fill both; the renderer uses `rgba`.
struct TextureData {
  std::string name;
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> rgba;
  std::vector<uint8_t> encoded;
};

struct ModelData {
  std::vector<SkinnedVertex> vertices;
  std::vector<uint32_t> indices;
  std::vector<MeshPart> parts;
  std::vector<MeshData> meshes;
  std::vector<MaterialData> materials;
  std::vector<TextureData> textures;
  glm::vec3 boundsMin{0.0f};  // bind pose, model space
  glm::vec3 boundsMax{0.0f};
  AnimatedModelData skeleton;
  std::string importer;  // which pipeline importer read the source ("gltf", "assimp"); may be empty
};

}  // namespace engine
