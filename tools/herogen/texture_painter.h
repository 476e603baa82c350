#pragma once
// TexturePainter: paints the character's colour texture procedurally and encodes it as PNG.
//
// The image is square RGB, 8 bits per channel, rows top to bottom (v down). Each atlas region of
// uv_layout.h is painted in its part's local (around, along) coordinates: skin, hair and a face
// on the head, a striped shirt with a collar, a belt and trousers on the torso, short sleeves on
// the arms, trousers on the legs and shoes with soles and laces on the feet. Low-frequency value
// noise and ambient shading keep the surfaces from looking flat. Everything is a pure function of
// the pixel position, so the bytes are the same on every run.

#include <cstdint>
#include <vector>

namespace herogen {

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;  // width * height * 3
};

RgbImage PaintHeroTexture(int size);

// PNG bytes of an RGB image (stb's encoder; deterministic for the same pixels).
std::vector<uint8_t> EncodePng(const RgbImage& image);

}  // namespace herogen
