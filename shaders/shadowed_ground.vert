#version 330 core
// The ground, lit like everything else and darkened where the key light's shadow map says the
// light is blocked.

uniform mat4 matW;
uniform mat4 matWVP;
uniform mat4 matLightVP;  // world -> the shadow map's clip space

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv0;

out vec3 worldPosition;
out vec3 worldNormal;
out vec2 uv0;
out vec4 lightClip;

void main() {
  vec4 world = matW * vec4(inPosition, 1.0);
  worldPosition = world.xyz;
  worldNormal = mat3(matW) * inNormal;
  uv0 = inUv0;
  lightClip = matLightVP * world;
  gl_Position = matWVP * vec4(inPosition, 1.0);
}
