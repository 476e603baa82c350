#version 330 core

uniform float strength;  // darkness at the centre, 0..1

in vec2 local;
out vec4 fragColor;

void main() {
  float r = length(local);
  // A smooth falloff to zero at the rim, darker in the middle.
  float shade = strength * (1.0 - smoothstep(0.15, 1.0, r));
  fragColor = vec4(0.0, 0.0, 0.0, shade);
}
