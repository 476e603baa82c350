#pragma once
// Texture2D: an RGBA8 GL texture with mipmaps, repeat wrapping and trilinear filtering.
//
// Pixels come top row first (as images and the content files store them); glTF and this engine
// use top-left UV origin, so the rows are uploaded as they are and sampled with v pointing down.

#include <cstdint>
#include <memory>

namespace engine {

class Texture2D {
 public:
  Texture2D(int width, int height, const uint8_t* rgba);
  ~Texture2D();
  Texture2D(const Texture2D&) = delete;
  Texture2D& operator=(const Texture2D&) = delete;

  // A loud magenta/black checkerboard: what a missing or broken texture shows, on purpose.
  static std::unique_ptr<Texture2D> MissingTexture();
  // A two-tone checkerboard with `cells` cells across; handy for grounds and tests.
  static std::unique_ptr<Texture2D> Checker(int size, int cells, const uint8_t a[3],
                                            const uint8_t b[3]);

  void Bind(int unit) const;
  unsigned Handle() const { return texture_; }
  int Width() const { return width_; }
  int Height() const { return height_; }

 private:
  unsigned texture_ = 0;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace engine
