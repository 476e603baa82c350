#include "tools/inspect/lod_views.h"

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "engine/graphics/mesh_lod.h"

namespace inspect {
namespace {

// The model without its triangles: vertices, skeleton, materials and textures, one mesh that the
// caller fills with parts.
engine::ModelData WithoutTriangles(const engine::ModelData& model) {
  engine::ModelData copy;
  copy.vertices = model.vertices;
  copy.materials = model.materials;
  copy.textures = model.textures;
  copy.boundsMin = model.boundsMin;
  copy.boundsMax = model.boundsMax;
  copy.skeleton = model.skeleton;
  copy.importer = model.importer;
  return copy;
}

void CheckParts(const engine::ModelData& model) {
  for (size_t p = 0; p < model.parts.size(); ++p) {
    if (!engine::PartInRange(model, model.parts[p])) {
      throw std::runtime_error("mesh part " + std::to_string(p) +
                               " lies outside the model's vertices or indices");
    }
  }
}

void AddPart(engine::ModelData* model, const engine::MeshPart& source,
             const std::vector<uint32_t>& indices, uint32_t material) {
  engine::MeshPart part = source;
  part.firstIndex = static_cast<uint32_t>(model->indices.size());
  part.indexCount = static_cast<uint32_t>(indices.size());
  part.material = material;
  model->indices.insert(model->indices.end(), indices.begin(), indices.end());
  model->parts.push_back(part);
}

void OneMesh(engine::ModelData* model, const char* name) {
  model->meshes = {{name, 0, static_cast<uint32_t>(model->parts.size())}};
}

}  // namespace

glm::vec3 RegionColor(int bone) {
  // Hues a golden-ratio step apart; HSV to RGB at saturation 0.55, value 0.95.
  const float hue = std::fmod(0.13f + 0.618034f * static_cast<float>(bone < 0 ? 0 : bone), 1.0f);
  const float s = 0.55f, v = 0.95f;
  glm::vec3 rgb;
  for (int c = 0; c < 3; ++c) {
    const float k =
        std::fmod(static_cast<float>(5 - 2 * c) + hue * 6.0f, 6.0f);  // r: 5, g: 3, b: 1
    rgb[c] = v - v * s * std::fmax(0.0f, std::fmin(std::fmin(k, 4.0f - k), 1.0f));
  }
  return rgb;
}

engine::ModelData ModelAtLod(const engine::ModelData& model, int level) {
  CheckParts(model);
  engine::ModelData result = WithoutTriangles(model);
  for (const engine::MeshPart& part : model.parts)
    AddPart(&result, part, engine::PartAtLod(model, part, level), part.material);
  OneMesh(&result, "level of detail");
  return result;
}

engine::ModelData RegionModel(const engine::ModelData& model) {
  CheckParts(model);
  engine::ModelData result = WithoutTriangles(model);
  result.materials.clear();
  result.textures.clear();
  std::map<int, uint32_t> materialOfBone;
  for (const engine::MeshPart& part : model.parts) {
    for (const auto& [bone, list] : engine::IndicesByRegion(model, part)) {
      auto found = materialOfBone.find(bone);
      if (found == materialOfBone.end()) {
        engine::MaterialData material;
        material.name = "region " + std::to_string(bone);
        material.diffuseColor = glm::vec4(RegionColor(bone), 1.0f);
        material.specularColor = glm::vec3(0.1f);
        found = materialOfBone.emplace(bone, static_cast<uint32_t>(result.materials.size())).first;
        result.materials.push_back(material);
      }
      AddPart(&result, part, list, found->second);
    }
  }
  OneMesh(&result, "bone regions");
  return result;
}

}  // namespace inspect
