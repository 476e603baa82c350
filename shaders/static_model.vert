#version 330 core
// The static-model effect: unskinned meshes (ground, props, attachments) lit like animated ones.

uniform mat4 matW;
uniform mat4 matWVP;

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv0;

out vec3 worldPosition;
out vec3 worldNormal;
out vec2 uv0;

void main() {
  vec4 world = matW * vec4(inPosition, 1.0);
  worldPosition = world.xyz;
  // World transforms here are rotations, translations and uniform scales, so the upper 3x3 of
  // matW carries normals correctly once they are renormalised per pixel.
  worldNormal = mat3(matW) * inNormal;
  uv0 = inUv0;
  gl_Position = matWVP * vec4(inPosition, 1.0);
}
