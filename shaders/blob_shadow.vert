#version 330 core
// A soft round shadow on the ground under a character: one level quad through `center`.

uniform mat4 matVP;
uniform vec3 center;  // on the ground
uniform vec2 radii;   // x and z half-extents in metres

layout(location = 0) in vec2 inCorner;  // -1..1

out vec2 local;

void main() {
  local = inCorner;
  vec3 world = center + vec3(inCorner.x * radii.x, 0.0, inCorner.y * radii.y);
  gl_Position = matVP * vec4(world, 1.0);
}
