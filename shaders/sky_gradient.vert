#version 330 core
// The sky: a full-screen triangle behind everything, shaded by the view direction's height.

uniform mat4 matInverseVP;

out vec3 viewDirection;

void main() {
  vec2 corner = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);
  vec4 farPoint = matInverseVP * vec4(corner, 1.0, 1.0);
  vec4 nearPoint = matInverseVP * vec4(corner, -1.0, 1.0);
  viewDirection = farPoint.xyz / farPoint.w - nearPoint.xyz / nearPoint.w;
  gl_Position = vec4(corner, 1.0, 1.0);
}
