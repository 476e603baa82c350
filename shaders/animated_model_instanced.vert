#version 330 core
// The instanced skinned effect's vertex stage: one draw covers every character of a crowd.
//
// gl_InstanceID picks the character. Its palette is bonesPerInstance matrices starting at matrix
// gl_InstanceID * bonesPerInstance of the bonePalette texture buffer, and its world matrix is
// matrix gl_InstanceID of the instanceWorlds texture buffer; each matrix is four RGBA32F texels,
// its columns. The blend itself is the single-character shader's (four bones, the fourth weight
// recomputed so the weights sum to one). Compiled with PASS_THROUGH defined it skips the palette
// and uses the bind pose, the baseline the skinning cost is measured against. Its outputs are those
// animated_model.frag reads.

uniform mat4 matVP;  // view * projection
uniform mat4 matVI;  // view inverse: its last column is the eye position
uniform samplerBuffer bonePalette;
uniform samplerBuffer instanceWorlds;
uniform int bonesPerInstance;

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv0;
layout(location = 3) in ivec4 inBoneIndices;
layout(location = 4) in vec4 inBoneWeights;

out vec3 worldPosition;
out vec3 worldNormal;
out vec2 uv0;
out float debugWeight;
flat out vec3 eyePosition;

mat4 FetchMatrix(samplerBuffer buffer, int matrix) {
  int texel = matrix * 4;
  return mat4(texelFetch(buffer, texel), texelFetch(buffer, texel + 1),
              texelFetch(buffer, texel + 2), texelFetch(buffer, texel + 3));
}

void main() {
  mat4 world = FetchMatrix(instanceWorlds, gl_InstanceID);
#ifdef PASS_THROUGH
  vec4 skinnedPosition = vec4(inPosition, 1.0);
  vec3 skinnedNormal = inNormal;
#else
  int base = gl_InstanceID * bonesPerInstance;
  int last = bonesPerInstance - 1;
  vec4 weights = inBoneWeights;
  weights.w = 1.0 - weights.x - weights.y - weights.z;
  mat4 skin = weights.x * FetchMatrix(bonePalette, base + clamp(inBoneIndices.x, 0, last)) +
              weights.y * FetchMatrix(bonePalette, base + clamp(inBoneIndices.y, 0, last)) +
              weights.z * FetchMatrix(bonePalette, base + clamp(inBoneIndices.z, 0, last)) +
              weights.w * FetchMatrix(bonePalette, base + clamp(inBoneIndices.w, 0, last));
  vec4 skinnedPosition = skin * vec4(inPosition, 1.0);
  vec3 skinnedNormal = mat3(skin) * inNormal;
#endif
  vec4 position = world * skinnedPosition;
  worldPosition = position.xyz;
  worldNormal = mat3(world) * skinnedNormal;
  uv0 = inUv0;
  eyePosition = matVI[3].xyz;
  debugWeight = 0.0;
  gl_Position = matVP * position;
}
