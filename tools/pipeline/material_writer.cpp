#include "tools/pipeline/material_writer.h"

namespace pipeline {

void MaterialWriter::Write(ByteWriter& out, const engine::ModelData& model) {
  out.U32(uint32_t(model.materials.size()));
  for (const engine::MaterialData& material : model.materials) {
    out.String(material.name);
    out.Vec(material.diffuseColor);
    out.Vec(material.specularColor);
    out.F32(material.specularPower);
    out.I32(material.texture);
    out.Vec(material.uvTile);
  }
}

}  // namespace pipeline
