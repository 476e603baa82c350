#version 330 core
// Coloured debug lines (skeleton overlay) in world space.

uniform mat4 matVP;

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec4 inColor;

out vec4 color;

void main() {
  color = inColor;
  gl_Position = matVP * vec4(inPosition, 1.0);
}
