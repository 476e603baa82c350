#include "engine/graphics/gpu_model.h"

#include <cstdio>

#include "engine/graphics/closed_surface.h"
#include "engine/graphics/gl.h"
#include "engine/graphics/skin_influences.h"

namespace engine {

GpuModel::GpuModel(const ModelData& model, const std::string& sourceName, bool levelsOfDetail) {
  // The coarser levels' indices follow the model's own in one index buffer.
  std::vector<uint32_t> indices = model.indices;
  std::vector<std::array<IndexRange, kLodLevels>> lods;
  for (const MeshPart& part : model.parts) {
    std::array<IndexRange, kLodLevels> levels;
    const bool inRange = PartInRange(model, part);
    const bool closed =
        inRange && IsClosedSurface(model, part.firstVertex, model.indices.data() + part.firstIndex,
                                   part.indexCount);
    levels.fill({part.firstIndex, part.indexCount, closed});
    if (levelsOfDetail && inRange) {
      for (int level = 1; level < kLodLevels; ++level) {
        const std::vector<uint32_t> simplified = PartAtLod(model, part, level);
        const bool closed =
            IsClosedSurface(model, part.firstVertex, simplified.data(), simplified.size());
        levels[level] = {static_cast<uint32_t>(indices.size()),
                         static_cast<uint32_t>(simplified.size()), closed};
        indices.insert(indices.end(), simplified.begin(), simplified.end());
      }
    }
    lods.push_back(levels);
  }
  mesh_ = std::make_unique<MeshBuffer>(model.vertices, indices);
  std::unique_ptr<Texture2D> missing;
  for (const TextureData& texture : model.textures) {
    const bool valid =
        texture.width > 0 && texture.height > 0 &&
        texture.rgba.size() == static_cast<size_t>(texture.width) * texture.height * 4;
    if (valid) {
      textures_.push_back(
          std::make_unique<Texture2D>(texture.width, texture.height, texture.rgba.data()));
    } else {
      std::fprintf(stderr, "warning: %s: texture '%s' has no usable pixels; showing a checker\n",
                   sourceName.c_str(), texture.name.c_str());
      textures_.push_back(Texture2D::MissingTexture());
    }
  }
  for (const MaterialData& source : model.materials) {
    Material material;
    material.light = source;
    material.uvTile = source.uvTile;
    if (source.texture >= 0) {
      if (static_cast<size_t>(source.texture) < textures_.size()) {
        material.texture = textures_[source.texture].get();
      } else {
        std::fprintf(stderr,
                     "warning: %s: material '%s' names missing texture %d; showing a checker\n",
                     sourceName.c_str(), source.name.c_str(), source.texture);
        if (!missing) missing = Texture2D::MissingTexture();
        material.texture = missing.get();
      }
    }
    materials_.push_back(material);
  }
  if (missing) textures_.push_back(std::move(missing));
  if (materials_.empty()) materials_.push_back(Material{});
  for (size_t i = 0; i < model.parts.size(); ++i) {
    const MeshPart& part = model.parts[i];
    const uint32_t material = part.material < materials_.size() ? part.material : 0;
    const int skinVariant = PartSkinVariant(model, part);
    parts_.push_back(
        {part.firstIndex, part.indexCount, part.firstVertex, material, skinVariant, lods[i]});
    ++partsPerSkinVariant_[skinVariant];
  }
}

void GpuModel::Draw(AnimatedModelEffect& effect) const {
  effect.Apply();
  mesh_->Bind();
  for (const Part& part : parts_) {
    const Material& material = materials_[part.material];
    effect.Lighting().SetMaterial(material.light);
    effect.Lighting().SetTexture(material.texture, material.uvTile);
    mesh_->DrawRange(part.firstIndex, part.indexCount, part.firstVertex);
  }
}

size_t GpuModel::DrawInstanced(const LightingUniforms& lighting, uint32_t instances,
                               int skinVariant, int lod, bool cullClosedBackFaces) const {
  lod = lod < 0 ? 0 : (lod >= kLodLevels ? kLodLevels - 1 : lod);
  mesh_->Bind();
  size_t draws = 0;
  for (const Part& part : parts_) {
    if (skinVariant != 0 && part.skinVariant != skinVariant) continue;
    const Material& material = materials_[part.material];
    lighting.SetMaterial(material.light);
    lighting.SetTexture(material.texture, material.uvTile);
    const IndexRange& range = part.lods[lod];
    const bool cull = cullClosedBackFaces && range.closed;
    if (cull) glEnable(GL_CULL_FACE);
    glDrawElementsInstancedBaseVertex(
        GL_TRIANGLES, static_cast<GLsizei>(range.count), GL_UNSIGNED_INT,
        reinterpret_cast<const void*>(static_cast<size_t>(range.first) * sizeof(uint32_t)),
        static_cast<GLsizei>(instances), static_cast<GLint>(part.firstVertex));
    if (cull) glDisable(GL_CULL_FACE);
    ++draws;
  }
  return draws;
}

size_t GpuModel::TrianglesAtLod(int lod) const {
  lod = lod < 0 ? 0 : (lod >= kLodLevels ? kLodLevels - 1 : lod);
  size_t triangles = 0;
  for (const Part& part : parts_) triangles += part.lods[lod].count / 3;
  return triangles;
}

size_t GpuModel::PartsCullingBackFacesAtLod(int lod) const {
  lod = lod < 0 ? 0 : (lod >= kLodLevels ? kLodLevels - 1 : lod);
  size_t parts = 0;
  for (const Part& part : parts_) parts += part.lods[lod].closed;
  return parts;
}

size_t GpuModel::PartsWithSkinVariant(int skinVariant) const {
  return skinVariant > 0 && skinVariant < 5 ? partsPerSkinVariant_[skinVariant] : 0;
}

void GpuModel::DrawGeometry() const {
  mesh_->Bind();
  for (const Part& part : parts_)
    mesh_->DrawRange(part.firstIndex, part.indexCount, part.firstVertex);
}

}  // namespace engine
