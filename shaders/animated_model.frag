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

// Blue (no influence) through green to red (full influence).
vec3 Heat(float t) {
  t = clamp(t, 0.0, 1.0);
  return t < 0.5 ? mix(vec3(0.05, 0.1, 0.6), vec3(0.1, 0.8, 0.2), t * 2.0)
                 : mix(vec3(0.1, 0.8, 0.2), vec3(0.95, 0.1, 0.05), t * 2.0 - 1.0);
}

void main() {
  if (debugBone >= 0) {
    float shade = 0.35 + 0.65 * abs(normalize(worldNormal).y * 0.5 + 0.5);
    fragColor = vec4(Heat(debugWeight) * shade, 1.0);
    return;
  }
  fragColor = ShadeSurface(worldPosition, worldNormal, eyePosition, uv0);
}
