#pragma once
// GpuModel: a ModelData's meshes, materials and textures uploaded for drawing.
//
// One MeshBuffer holds every vertex and index of the model; each MeshPart is drawn with its
// material's LightMaterial values and texture. A material whose texture is missing or undecodable
// gets the engine's magenta checker and a warning naming it, so the problem shows instead of
// hiding. Each part also records its skin variant (skin_influences.h), the blend width the
// instanced effect draws it with, and kLodLevels index ranges (mesh_lod.h): level 0 is the part
// as authored; the coarser levels, when asked for (only crowds draw them), are built at load and
// appended to the same index buffer, and otherwise every level is the authored part. Each level
// also records whether its triangles form a closed surface (closed_surface.h), whose back faces
// are hidden behind its front faces, so that the crowd's passes may cull them. The bone palette is
// the caller's business: set it on the effect before Draw().

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "engine/content/light_material.h"
#include "engine/content/model_data.h"
#include "engine/graphics/animated_model_effect.h"
#include "engine/graphics/lighting_uniforms.h"
#include "engine/graphics/mesh_buffer.h"
#include "engine/graphics/mesh_lod.h"
#include "engine/graphics/texture2d.h"

namespace engine {

class GpuModel {
 public:
  // `sourceName` names the model in warnings. `levelsOfDetail` builds the coarser levels.
  GpuModel(const ModelData& model, const std::string& sourceName, bool levelsOfDetail = false);

  // Draws every part with `effect`, whose camera, lights and palette are already set.
  void Draw(AnimatedModelEffect& effect) const;
  // Draws every part whose skin variant is `skinVariant` (0: every part) `instances` times, one
  // instanced draw per part, setting each part's material through `lighting` (the instanced crowd
  // effect's, whose program is current), at level of detail `lod` (0: full). Parts are drawn
  // two-sided (face culling off, as the caller leaves it) unless `cullClosedBackFaces` and the
  // part is closed at that level; the instances' world matrices must then not mirror.
  // Returns the draws.
  size_t DrawInstanced(const LightingUniforms& lighting, uint32_t instances, int skinVariant = 0,
                       int lod = 0, bool cullClosedBackFaces = false) const;
  // Parts that are closed at level `lod`, whose back faces are culled when asked.
  size_t PartsCullingBackFacesAtLod(int lod) const;
  // Triangles drawn per instance at `lod`, summed over the parts.
  size_t TrianglesAtLod(int lod) const;
  // How many parts use each skin variant: PartsWithSkinVariant(1) are the rigid ones.
  size_t PartsWithSkinVariant(int skinVariant) const;
  // Draws the parts with whatever program and material are current (debug passes).
  void DrawGeometry() const;

  const MeshBuffer& Mesh() const { return *mesh_; }

 private:
  struct Material {
    LightMaterial light;
    const Texture2D* texture = nullptr;
    glm::vec2 uvTile{1.0f};
  };
  struct IndexRange {
    uint32_t first, count;
    bool closed;  // a closed surface: its back faces may be culled
  };
  struct Part {
    uint32_t firstIndex, indexCount, firstVertex, material;
    int skinVariant;  // 1, 2 or 4 bones blended per vertex
    std::array<IndexRange, kLodLevels> lods;
  };
  std::unique_ptr<MeshBuffer> mesh_;
  std::vector<std::unique_ptr<Texture2D>> textures_;
  std::vector<Material> materials_;
  std::vector<Part> parts_;
  size_t partsPerSkinVariant_[5] = {0, 0, 0, 0, 0};  // indexed by 1, 2 or 4; counted at load
};

}  // namespace engine
