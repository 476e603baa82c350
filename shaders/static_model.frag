#version 330 core
#include "lighting.glsl"

uniform vec3 eyePosition;

in vec3 worldPosition;
in vec3 worldNormal;
in vec2 uv0;

out vec4 fragColor;

void main() {
  fragColor = ShadeSurface(worldPosition, worldNormal, eyePosition, uv0);
}
