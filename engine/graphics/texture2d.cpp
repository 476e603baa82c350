#include "engine/graphics/texture2d.h"

#include <vector>

#include "engine/graphics/gl.h"

namespace engine {

Texture2D::Texture2D(int width, int height, const uint8_t* rgba) : width_(width), height_(height) {
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
}

Texture2D::~Texture2D() {
  if (texture_) glDeleteTextures(1, &texture_);
}

void Texture2D::Bind(int unit) const {
  glActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(GL_TEXTURE_2D, texture_);
}

std::unique_ptr<Texture2D> Texture2D::Checker(int size, int cells, const uint8_t a[3],
                                              const uint8_t b[3]) {
  std::vector<uint8_t> pixels(static_cast<size_t>(size) * size * 4);
  const int cell = size / cells > 0 ? size / cells : 1;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const uint8_t* color = ((x / cell + y / cell) % 2) ? a : b;
      uint8_t* p = &pixels[(static_cast<size_t>(y) * size + x) * 4];
      p[0] = color[0];
      p[1] = color[1];
      p[2] = color[2];
      p[3] = 255;
    }
  }
  return std::make_unique<Texture2D>(size, size, pixels.data());
}

std::unique_ptr<Texture2D> Texture2D::MissingTexture() {
  const uint8_t magenta[3] = {255, 0, 255};
  const uint8_t black[3] = {0, 0, 0};
  return Checker(64, 8, magenta, black);
}

}  // namespace engine
