#version 330 core
// Dear ImGui's draw lists: 2D vertices in pixels, top-left origin, with a texture coordinate into
// the font atlas and a vertex colour.

uniform mat4 matProjection;

layout(location = 0) in vec2 inPosition;
layout(location = 1) in vec2 inUv;
layout(location = 2) in vec4 inColor;

out vec2 uv;
out vec4 color;

void main() {
  uv = inUv;
  color = inColor;
  gl_Position = matProjection * vec4(inPosition, 0.0, 1.0);
}
