#include "engine/content/material_reader.h"

namespace engine {

namespace cf = content_format;

void MaterialReader::Read(ByteReader& in, ModelData& model) {
  uint32_t count = in.Count("material count", cf::kMaxMaterials, 4 + 44);
  model.materials.resize(count);
  for (MaterialData& material : model.materials) {
    material.name = in.String("material name");
    material.diffuseColor = in.FiniteVec4("diffuse colour");
    material.specularColor = in.FiniteVec3("specular colour");
    material.specularPower = in.FiniteF32("specular power");
    uint64_t textureAt = in.Offset();
    material.texture = in.I32("material texture");
    if (material.texture < -1 || material.texture >= int64_t(model.textures.size())) {
      in.FailAt(textureAt, "material '" + material.name + "' texture index " +
                               std::to_string(material.texture) + " is out of range");
    }
    material.uvTile.x = in.FiniteF32("uv tile");
    material.uvTile.y = in.FiniteF32("uv tile");
  }
  in.ExpectEnd("the material section");
}

}  // namespace engine
