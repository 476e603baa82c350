#version 330 core

uniform vec3 zenithColor;
uniform vec3 horizonColor;
uniform vec3 groundColor;

in vec3 viewDirection;
out vec4 fragColor;

void main() {
  float height = normalize(viewDirection).y;
  vec3 sky = mix(horizonColor, zenithColor, pow(clamp(height, 0.0, 1.0), 0.6));
  vec3 below = mix(horizonColor, groundColor, clamp(-height * 4.0, 0.0, 1.0));
  fragColor = vec4(height >= 0.0 ? sky : below, 1.0);
}
