#include "engine/graphics/heatmap_palette.h"

#include <algorithm>

#include "engine/graphics/text_overlay.h"

namespace engine {

// Viridis at ten even steps (#440154 ... #FDE725).
const glm::vec3 kHeatmapPalette[kHeatmapStops] = {
    {0.267f, 0.005f, 0.329f}, {0.282f, 0.157f, 0.471f}, {0.243f, 0.290f, 0.537f},
    {0.192f, 0.408f, 0.557f}, {0.149f, 0.510f, 0.557f}, {0.122f, 0.620f, 0.537f},
    {0.208f, 0.718f, 0.475f}, {0.427f, 0.804f, 0.349f}, {0.706f, 0.871f, 0.173f},
    {0.992f, 0.906f, 0.145f},
};

glm::vec3 HeatmapColor(float t) {
  const float scaled = std::clamp(t, 0.0f, 1.0f) * float(kHeatmapStops - 1);
  const int i = std::min(int(scaled), kHeatmapStops - 2);
  return glm::mix(kHeatmapPalette[i], kHeatmapPalette[i + 1], scaled - float(i));
}

void AddHeatmapKey(TextOverlay& text, float x, float y, float width, float height) {
  constexpr int kSlices = 48;
  constexpr float kScale = 1.5f;
  const glm::vec4 ink(1.0f, 1.0f, 1.0f, 1.0f);
  text.Panel(x - 58.0f, y - 24.0f, width + 62.0f, height + 32.0f,
             glm::vec4(0.08f, 0.08f, 0.1f, 1.0f));
  text.Print(x - 52.0f, y - 18.0f, "weight", ink, kScale);
  for (int i = 0; i < kSlices; ++i) {
    // Slice i covers weights from 1 - (i + 1) / n to 1 - i / n; its colour is the middle one.
    const float top = y + height * float(i) / kSlices;
    const glm::vec3 colour = HeatmapColor(1.0f - (float(i) + 0.5f) / kSlices);
    text.Panel(x, top, width, height / kSlices + 0.5f, glm::vec4(colour, 1.0f));
  }
  const char* labels[3] = {"1", "0.5", "0"};
  for (int i = 0; i < 3; ++i) {
    const float labelY = y + height * 0.5f * float(i) - 5.0f;
    text.Print(x - 8.0f - TextOverlay::TextWidth(labels[i], kScale), labelY, labels[i], ink,
               kScale);
  }
}

}  // namespace engine
