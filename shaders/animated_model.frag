#version 330 core
// The animated-model effect's pixel stage: the shared Phong lighting, or a debug view.
#include "lighting.glsl"

uniform int debugBone;

in vec3 worldPosition;
in vec3 worldNormal;
in vec2 uv0;
in float debugWeight;
flat in vec3 eyePosition;

out vec4 fragColor;

// The heatmap's colour stops (engine/graphics/heatmap_palette.h, viridis), weight 0 to 1.
uniform vec3 heatPalette[HEATMAP_STOPS];

vec3 Heat(float t) {
  float scaled = clamp(t, 0.0, 1.0) * float(HEATMAP_STOPS - 1);
  int i = min(int(scaled), HEATMAP_STOPS - 2);
  return mix(heatPalette[i], heatPalette[i + 1], scaled - float(i));
}

void main() {
  if (debugBone >= 0) {
    // A little shape from the normal, kept mild so the colour still reads against the key.
    float shade = 0.75 + 0.25 * abs(normalize(worldNormal).y * 0.5 + 0.5);
    fragColor = vec4(Heat(debugWeight) * shade, 1.0);
    return;
  }
  fragColor = ShadeSurface(worldPosition, worldNormal, eyePosition, uv0);
}
