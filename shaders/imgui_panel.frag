#version 330 core

uniform sampler2D atlas;

in vec2 uv;
in vec4 color;
out vec4 fragColor;

void main() { fragColor = color * texture(atlas, uv); }
