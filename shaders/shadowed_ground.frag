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

// The fraction of the key light that is blocked, 0..1, from a 3x3 filtered comparison; 0 outside
// the map.
float Shadow() {
  vec3 p = lightClip.xyz / lightClip.w * 0.5 + 0.5;
  if (lightClip.w <= 0.0 || any(lessThan(p, vec3(0.0))) || any(greaterThan(p, vec3(1.0)))) {
    return 0.0;
  }
  float lit = 0.0;
  for (int y = -1; y <= 1; ++y) {
    for (int x = -1; x <= 1; ++x) {
      lit += texture(shadowMap, vec3(p.xy + vec2(x, y) * shadowTexel * 1.5, p.z));
    }
  }
  // Fade out toward the map's edge so its square boundary never shows.
  vec2 edge = min(p.xy, 1.0 - p.xy);
  float fade = smoothstep(0.0, 0.08, min(edge.x, edge.y));
  return (1.0 - lit / 9.0) * fade;
}

void main() {
  vec4 lit = ShadeSurface(worldPosition, worldNormal, eyePosition, uv0);
  vec3 albedo = diffuseColor.rgb;
  if (diffuseTextureEnabled) albedo *= texture(diffuseTexture, uv0 * uvTile).rgb;
  vec3 n = normalize(worldNormal);
  vec3 toEye = normalize(eyePosition - worldPosition);
  vec3 key = OmniLight(light1Position, light1Color, worldPosition, n, toEye, albedo);
  fragColor = vec4(lit.rgb - key * Shadow() * shadowDarkness, lit.a);
}
