#version 330 core
// Screen-space overlay quads (text glyph segments and panel backgrounds), positions in pixels
// from the top-left corner.

uniform vec2 screenSize;

layout(location = 0) in vec2 inPosition;
layout(location = 1) in vec4 inColor;

out vec4 color;

void main() {
  color = inColor;
  vec2 ndc = inPosition / screenSize * 2.0 - 1.0;
  gl_Position = vec4(ndc.x, -ndc.y, 0.0, 1.0);
}
