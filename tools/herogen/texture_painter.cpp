#include "texture_painter.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <stb/stb_image_write.h>
#include <glm/glm.hpp>

#include "skin_weights.h"
#include "uv_layout.h"

namespace herogen {
namespace {

using Color = glm::vec3;

constexpr float kPi = 3.14159265358979f;
const Color kSkin{0.86f, 0.66f, 0.52f};
const Color kHair{0.23f, 0.14f, 0.08f};
const Color kShirt{0.16f, 0.42f, 0.60f};
const Color kShirtStripe{0.86f, 0.88f, 0.84f};
const Color kBelt{0.33f, 0.20f, 0.11f};
const Color kBuckle{0.86f, 0.72f, 0.32f};
const Color kTrousers{0.20f, 0.24f, 0.36f};
const Color kShoe{0.62f, 0.14f, 0.11f};
const Color kSole{0.90f, 0.89f, 0.85f};

// Integer hash of a lattice point, so the noise has no hidden state and no platform dependence.
float Hash(int x, int y, int seed) {
  uint32_t h = static_cast<uint32_t>(x) * 374761393u + static_cast<uint32_t>(y) * 668265263u +
               static_cast<uint32_t>(seed) * 2246822519u;
  h = (h ^ (h >> 13)) * 1274126177u;
  h ^= h >> 16;
  return static_cast<float>(h & 0xffffu) / 65535.0f;
}

// Smooth value noise in [0, 1] at a frequency of one lattice cell per unit.
float ValueNoise(float x, float y, int seed) {
  const int ix = static_cast<int>(std::floor(x)), iy = static_cast<int>(std::floor(y));
  const float fx = x - ix, fy = y - iy;
  const float sx = fx * fx * (3.0f - 2.0f * fx), sy = fy * fy * (3.0f - 2.0f * fy);
  const float a = Hash(ix, iy, seed), b = Hash(ix + 1, iy, seed);
  const float c = Hash(ix, iy + 1, seed), d = Hash(ix + 1, iy + 1, seed);
  return (a + (b - a) * sx) + ((c + (d - c) * sx) - (a + (b - a) * sx)) * sy;
}

// Gentle brightness variation: two octaves of noise around 1.
float Mottle(float x, float y, int seed, float amount) {
  const float n = 0.65f * ValueNoise(x, y, seed) + 0.35f * ValueNoise(2.7f * x, 2.7f * y, seed + 7);
  return 1.0f + amount * (n - 0.5f) * 2.0f;
}

// 1 inside an ellipse, fading to 0 over `soft` (in the ellipse's normalised units).
float Ellipse(float x, float y, float cx, float cy, float rx, float ry, float soft = 0.15f) {
  const float d = std::sqrt(((x - cx) / rx) * ((x - cx) / rx) + ((y - cy) / ry) * ((y - cy) / ry));
  return 1.0f - SmoothStep(1.0f - soft, 1.0f + soft, d);
}

Color Mix(const Color& a, const Color& b, float t) {
  return a + (b - a) * std::clamp(t, 0.0f, 1.0f);
}

// How much a point faces forward: 1 at the front (around 0.5), -1 at the back.
float Frontness(float around) {
  return -std::cos(around * 2.0f * kPi);
}

Color PaintHead(float around, float along) {
  const float y = kHeadRingTopY - along * (kHeadRingTopY - kHeadRingBottomY);
  const float fx = (around - 0.5f) * 2.0f * kPi * 0.09f;  // metres across the face
  const float front = Frontness(around);
  Color c = kSkin * Mottle(around * 40.0f, along * 20.0f, 3, 0.04f);

  // Cheeks blush a little and the eye sockets sit in slight shade.
  for (float side : {1.0f, -1.0f}) {
    c = Mix(c, Color(0.88f, 0.52f, 0.46f),
            0.35f * Ellipse(fx, y, side * 0.045f, 1.655f, 0.018f, 0.014f, 0.6f));
    c *= 1.0f - 0.10f * Ellipse(fx, y, side * 0.032f, 1.697f, 0.022f, 0.014f, 0.6f);
  }
  if (front > 0.4f) {
    for (float side : {1.0f, -1.0f}) {
      const float ex = side * 0.032f, ey = 1.697f;
      c = Mix(c, Color(0.96f, 0.95f, 0.92f), Ellipse(fx, y, ex, ey, 0.0135f, 0.0078f));
      c = Mix(c, Color(0.30f, 0.45f, 0.22f), Ellipse(fx, y, ex, ey, 0.0060f, 0.0060f));
      c = Mix(c, Color(0.04f, 0.03f, 0.03f), Ellipse(fx, y, ex, ey, 0.0030f, 0.0030f));
      c = Mix(c, Color(1.0f, 1.0f, 1.0f),
              Ellipse(fx, y, ex + 0.0018f, ey + 0.0018f, 0.0011f, 0.0011f));
      // Upper lid line and brow.
      c = Mix(c, Color(0.25f, 0.16f, 0.12f), Ellipse(fx, y, ex, ey + 0.0072f, 0.014f, 0.0016f));
      const float arch = 1.716f + 0.004f * (1.0f - ((fx - ex) / 0.02f) * ((fx - ex) / 0.02f));
      c = Mix(c, kHair, Ellipse(fx, y, ex, arch, 0.019f, 0.0032f));
    }
    // A closed smile: a curved band that rises at the corners.
    const float smile = 1.620f + 0.005f * (fx / 0.024f) * (fx / 0.024f);
    c = Mix(c, Color(0.66f, 0.30f, 0.30f), Ellipse(fx, y, 0.0f, smile, 0.024f, 0.0032f));
    // Nostril shade under the nose.
    c *= 1.0f - 0.25f * Ellipse(fx, y, 0.0f, 1.652f, 0.012f, 0.004f, 0.5f);
  }
  // Short hair: the hairline drops from the forehead to the nape, with a ragged fringe.
  const float hairline =
      1.752f - 0.052f * (1.0f - front) + 0.005f * std::sin(around * 2.0f * kPi * 13.0f);
  const float hair = SmoothStep(hairline - 0.004f, hairline + 0.004f, y);
  const Color strands = kHair * (0.8f + 0.4f * ValueNoise(around * 160.0f, along * 6.0f, 11));
  return Mix(c, strands, hair);
}

Color ShirtColor(float x, float y) {
  const float stripe = std::fmod(y + 10.0f, 0.055f);
  const float band = SmoothStep(0.0f, 0.003f, stripe) * (1.0f - SmoothStep(0.011f, 0.014f, stripe));
  Color c = Mix(kShirt, kShirtStripe, 0.85f * band);
  const float weave = 0.96f + 0.04f * (static_cast<int>(x * 900.0f + y * 900.0f) % 2);
  return c * weave * Mottle(x * 25.0f, y * 25.0f, 5, 0.06f);
}

Color TrouserColor(float x, float y) {
  const float twill = 0.95f + 0.05f * std::sin((x + y) * 2.0f * kPi * 300.0f);
  return kTrousers * twill * Mottle(x * 18.0f, y * 8.0f, 9, 0.10f);
}

Color PaintTorso(float around, float along) {
  const float y = kTorsoTopY - along * (kTorsoTopY - kTorsoBottomY);
  const float x = around;  // the torso is about one metre round, so around is in metres
  const float front = Frontness(around);
  if (y < 0.966f) {
    Color c = TrouserColor(x, y);
    const float seam = std::min(std::abs(around - 0.25f), std::abs(around - 0.75f));
    c *= 1.0f - 0.25f * (1.0f - SmoothStep(0.002f, 0.006f, seam));
    if (front > 0.95f && y > 0.86f)
      c *= 1.0f - 0.2f * (1.0f - SmoothStep(0.001f, 0.004f, std::abs(around - 0.505f)));
    return c;
  }
  if (y < 1.004f) {
    Color c = kBelt * Mottle(x * 60.0f, y * 60.0f, 13, 0.08f);
    const float edge = std::min(y - 0.966f, 1.004f - y);
    c *= 1.0f - 0.3f * (1.0f - SmoothStep(0.002f, 0.005f, edge));
    if (std::abs(around - 0.5f) < 0.028f) {
      const bool rim = std::abs(around - 0.5f) > 0.018f || edge < 0.01f;
      c = rim ? kBuckle : kBelt * 0.6f;
    }
    return c;
  }
  // V-neck: skin above the collar line at the front, with a dark trim along it.
  const float collar = 1.425f + 1.4f * std::abs(around - 0.5f);
  const float back_collar = 1.485f;
  const float line = front > 0.0f ? std::min(collar, back_collar) : back_collar;
  if (y > line + 0.006f) return kSkin * Mottle(x * 40.0f, y * 40.0f, 3, 0.04f);
  if (y > line) return kShirt * 0.55f;
  Color c = ShirtColor(x, y);
  if (y < 1.02f) c *= 0.85f;  // the shirt hem tucked into the belt
  return c;
}

Color PaintArm(float around, float along) {
  const float length = 0.60f;
  const float d = along * length;
  if (d < 0.03f) return kShirt;  // the rounded top of the shoulder
  if (d < 0.17f) return ShirtColor(around * 0.35f, 1.5f - d);
  if (d < 0.185f) return kShirt * 0.6f;  // sleeve hem
  return kSkin * Mottle(around * 12.0f, d * 30.0f, 17, 0.05f);
}

Color PaintHand(float around, float along) {
  Color c = kSkin * Mottle(around * 10.0f, along * 10.0f, 19, 0.04f);
  if (along > 0.85f) c = Mix(c, Color(0.93f, 0.76f, 0.70f), 0.5f);  // nails and finger tips
  return c;
}

Color PaintNeck(float around, float along) {
  Color c = kSkin * Mottle(around * 10.0f, along * 10.0f, 23, 0.04f);
  return c * (1.0f - 0.18f * SmoothStep(0.6f, 1.0f, along) * std::max(0.0f, Frontness(around)));
}

Color PaintLeg(float around, float along) {
  const float length = 0.89f;
  Color c = TrouserColor(around * 0.5f, along * length);
  const float seam = std::min(std::abs(around - 0.25f), std::abs(around - 0.75f));
  c *= 1.0f - 0.25f * (1.0f - SmoothStep(0.003f, 0.008f, seam));
  // Creases behind the knee and a worn lighter patch in front of it.
  const float knee = std::exp(-std::pow((along - 0.52f) / 0.05f, 2.0f));
  c *= 1.0f + 0.12f * knee * Frontness(around);
  if (along > 0.93f) c *= 0.8f;  // turned-up hem
  return c;
}

Color PaintFoot(float around, float along) {
  const float top = Frontness(around);  // 1 on the shoe's top, -1 under the sole
  Color c = kShoe * Mottle(around * 20.0f, along * 20.0f, 29, 0.06f);
  if (along > 0.82f) c = Mix(c, kSole, 0.8f);  // rubber toe cap
  if (along < 0.12f) c *= 0.75f;               // heel counter
  if (top > 0.75f && along > 0.30f && along < 0.68f) {
    const float lace = std::fmod(along * 40.0f, 1.0f);
    if (lace < 0.45f) c = Color(0.95f, 0.95f, 0.92f);
  }
  if (top < -0.35f) {
    c = kSole * (0.9f + 0.1f * (static_cast<int>(along * 60.0f) % 2));  // treaded sole
  } else if (top < -0.25f) {
    c = kSole * 0.55f;  // the welt line
  }
  return c;
}

struct Region {
  UvRect rect;
  Color (*paint)(float around, float along);
};

Color PaintSkin(float around, float along) {
  return kSkin * Mottle(around * 8.0f, along * 8.0f, 31, 0.03f);
}

const Region kRegions[] = {{kHeadRect, PaintHead}, {kTorsoRect, PaintTorso}, {kArmRect, PaintArm},
                           {kHandRect, PaintHand}, {kNeckRect, PaintNeck},   {kLegRect, PaintLeg},
                           {kFootRect, PaintFoot}, {kSkinRect, PaintSkin}};

uint8_t ToByte(float v) {
  return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

void AppendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<uint8_t>*>(context);
  const auto* bytes = static_cast<const uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

RgbImage PaintHeroTexture(int size) {
  RgbImage image;
  image.width = image.height = size;
  image.pixels.assign(static_cast<size_t>(size) * size * 3, 0);
  for (int py = 0; py < size; ++py) {
    for (int px = 0; px < size; ++px) {
      const float u = (px + 0.5f) / size, v = (py + 0.5f) / size;
      Color c(0.5f);  // unused atlas space
      for (const Region& r : kRegions) {
        if (u >= r.rect.u0 && u < r.rect.u0 + r.rect.width && v >= r.rect.v0 &&
            v < r.rect.v0 + r.rect.height) {
          c = r.paint((u - r.rect.u0) / r.rect.width, (v - r.rect.v0) / r.rect.height);
          break;
        }
      }
      uint8_t* p = &image.pixels[(static_cast<size_t>(py) * size + px) * 3];
      p[0] = ToByte(c.r);
      p[1] = ToByte(c.g);
      p[2] = ToByte(c.b);
    }
  }
  return image;
}

std::vector<uint8_t> EncodePng(const RgbImage& image) {
  std::vector<uint8_t> png;
  if (!stbi_write_png_to_func(AppendBytes, &png, image.width, image.height, 3, image.pixels.data(),
                              image.width * 3)) {
    png.clear();
  }
  return png;
}

}  // namespace herogen
