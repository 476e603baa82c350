#include "tools/pipeline/texture_writer.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "engine/content/content_format.h"
#include "engine/content/image.h"
#include "engine/content/texture_codec.h"

namespace pipeline {

namespace cf = engine::content_format;

void TextureWriter::Write(ByteWriter& out, const engine::ModelData& model) {
  out.U32(uint32_t(model.textures.size()));
  for (const engine::TextureData& texture : model.textures) {
    const std::vector<uint8_t>* image = &texture.encoded;
    std::vector<uint8_t> png;
    uint32_t encoding = engine::ImageEncodingOf(image->data(), image->size());
    if (encoding == 0) {
      if (texture.rgba.size() != size_t(texture.width) * texture.height * 4) {
        throw std::invalid_argument("WriteModel: texture '" + texture.name + "' has " +
                                    std::to_string(texture.rgba.size()) + " pixel bytes for " +
                                    std::to_string(texture.width) + "x" +
                                    std::to_string(texture.height));
      }
      png = engine::EncodePng(int(texture.width), int(texture.height), texture.rgba.data());
      if (png.empty())
        throw std::invalid_argument("WriteModel: texture '" + texture.name + "' cannot be encoded");
      image = &png;
      encoding = cf::kPngEncoding;
    }
    out.String(texture.name);
    out.U32(texture.width);
    out.U32(texture.height);
    out.U32(encoding);
    out.U32(uint32_t(image->size()));
    out.Bytes(image->data(), image->size());
  }
}

}  // namespace pipeline
