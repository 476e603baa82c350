#include "engine/content/texture_reader.h"

#include "engine/content/content_file.h"
#include "engine/content/texture_codec.h"

namespace engine {

namespace cf = content_format;

void TextureReader::Read(ByteReader& in, ModelData& model) {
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

}  // namespace engine
