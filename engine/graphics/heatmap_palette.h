#pragma once
// HeatmapPalette: the colours of the skin-weight heatmap (weight 0 to 1), viridis: perceptually
// uniform, light where the weight is high, and readable with the common colour-vision
// deficiencies. The shader interpolates the same stops (uploaded by AnimatedModelEffect), so a
// colour key drawn from HeatmapColor() matches the picture.
//
// AddHeatmapKey() queues the colour key (a vertical bar, 1 at the top, labelled) on a TextOverlay.
//
// Layout: kHeatmapStops colours at weights 0, 1/(n-1), ..., 1; linear in between.

#include <glm/glm.hpp>

namespace engine {

class TextOverlay;

constexpr int kHeatmapStops = 10;
extern const glm::vec3 kHeatmapPalette[kHeatmapStops];

// The colour of weight t (clamped to [0, 1]).
glm::vec3 HeatmapColor(float t);

// The key's bar fills (x, y, width, height) in pixels from the top left; its labels go to the left
// of the bar, so leave about 60 pixels free there.
void AddHeatmapKey(TextOverlay& text, float x, float y, float width, float height);

}  // namespace engine
