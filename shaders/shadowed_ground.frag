#version 330 core
#include "lighting.glsl"

uniform vec3 eyePosition;
uniform sampler2DShadow shadowMap;
uniform float shadowTexel;    // 1 / shadow map size
uniform float shadowDarkness;  // how much of the key light a full shadow removes

in vec3 worldPosition;
in vec3 worldNormal;
in vec2 uv0;
in vec4 lightClip;

out vec4 fragColor;

// The fraction of the key light that is blocked, 0..1, from four filtered comparisons; 0 outside
// the map. Each tap already blends a 2x2 texel block, so four taps 2.5 texels apart give a blur as
// wide as a 3x3 grid of taps 1.5 texels apart (the same variance) for less than half the reads:
// on a software renderer the ground's shadow reads are the largest cost of a frame.
float Shadow() {
  vec3 p = lightClip.xyz / lightClip.w * 0.5 + 0.5;
  if (lightClip.w <= 0.0 || any(lessThan(p, vec3(0.0))) || any(greaterThan(p, vec3(1.0)))) {
    return 0.0;
  }
  float spread = 1.25 * shadowTexel;
  float lit = texture(shadowMap, vec3(p.xy + vec2(-spread, -spread), p.z)) +
              texture(shadowMap, vec3(p.xy + vec2(spread, -spread), p.z)) +
              texture(shadowMap, vec3(p.xy + vec2(-spread, spread), p.z)) +
              texture(shadowMap, vec3(p.xy + vec2(spread, spread), p.z));
  // Fade out toward the map's edge so its square boundary never shows.
  vec2 edge = min(p.xy, 1.0 - p.xy);
  float fade = smoothstep(0.0, 0.08, min(edge.x, edge.y));
  return (1.0 - lit / 4.0) * fade;
}

void main() {
  // One texture read and one evaluation per light: the shadow scales the key light in place.
  fragColor = ShadeSurfaceWithKey(worldPosition, worldNormal, eyePosition, uv0,
                                  1.0 - Shadow() * shadowDarkness);
}
