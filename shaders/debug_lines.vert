#version 330 core
// Debug overlay lines and points (skeletons, axes), drawn in world space with a flat colour.

uniform mat4 matWVP;
uniform float pointSize;

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec4 inColor;

out vec4 color;

void main() {
  color = inColor;
  gl_PointSize = pointSize;
  gl_Position = matWVP * vec4(inPosition, 1.0);
}
