// Type readers for textures (PNG/JPEG files decoded to RGBA8 here, once per load) and materials.
#include "engine/content/content_file.h"
#include "engine/content/content_format.h"
#include "engine/content/texture_codec.h"
#include "engine/content/type_readers.h"

namespace engine {

namespace cf = content_format;

void ReadTextures(ByteReader& in, ModelData& model) {
  uint32_t count = in.Count("texture count", cf::kMaxTextures, 20);
  model.textures.resize(count);
  for (TextureData& texture : model.textures) {
    texture.name = in.String("texture name");
    uint64_t sizeAt = in.Offset();
    texture.width = in.U32("texture width");
    texture.height = in.U32("texture height");
    if (texture.width == 0 || texture.height == 0 || texture.width > cf::kMaxTextureSize ||
        texture.height > cf::kMaxTextureSize ||
        uint64_t(texture.width) * texture.height > cf::kMaxTexturePixels) {
      in.FailAt(sizeAt, "texture '" + texture.name + "' has a bad size " +
                            std::to_string(texture.width) + "x" + std::to_string(texture.height));
    }
    uint64_t encodingAt = in.Offset();
    uint32_t encoding = in.U32("texture encoding");
    if (encoding != cf::kPngEncoding && encoding != cf::kJpegEncoding) {
      in.FailAt(encodingAt, "texture '" + texture.name + "' has an unknown encoding '" +
                                TagName(encoding) + "'");
    }
    uint32_t byteCount = in.U32("texture byte count");
    uint64_t bytesAt = in.Offset();
    const uint8_t* bytes = in.Take(byteCount, "texture image");
    if (ImageEncodingOf(bytes, byteCount) != encoding) {
      in.FailAt(bytesAt, "texture '" + texture.name + "' is not the " +
                             (encoding == cf::kPngEncoding ? "PNG" : "JPEG") +
                             " file its header says");
    }
    std::string problem =
        DecodeImageRgba(bytes, byteCount, texture.width, texture.height, texture.rgba);
    if (!problem.empty()) in.FailAt(bytesAt, "texture '" + texture.name + "': " + problem);
    texture.encoded.assign(bytes, bytes + byteCount);
  }
  in.ExpectEnd("the texture section");
}

void ReadMaterials(ByteReader& in, ModelData& model) {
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
