#version 330 core
// The instanced skinned effect's vertex stage: one draw covers every character of a crowd.
//
// gl_InstanceID picks the character. Its palette is bonesPerInstance matrices starting at matrix
// gl_InstanceID * bonesPerInstance of the bonePalette texture buffer, and its world matrix is
// matrix gl_InstanceID of the instanceWorlds texture buffer; each matrix is three RGBA32F texels,
// its top three rows (the last row of an affine transform is 0, 0, 0, 1). The blend itself is the
// single-character shader's (four bones' rows, the fourth weight recomputed so the weights sum to
// one), stopping after the last non-zero weight. Compiled with PASS_THROUGH defined it skips the
// palette and uses the bind pose, the baseline the skinning cost is measured against: same vertex
// format, same world-matrix fetch and transform, same outputs (those animated_model.frag reads).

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

void main() {
  int worldRow = gl_InstanceID * 3;
  vec4 world0 = texelFetch(instanceWorlds, worldRow);
  vec4 world1 = texelFetch(instanceWorlds, worldRow + 1);
  vec4 world2 = texelFetch(instanceWorlds, worldRow + 2);
#ifdef PASS_THROUGH
  vec4 skinnedPosition = vec4(inPosition, 1.0);
  vec3 skinnedNormal = inNormal;
#else
  int base = gl_InstanceID * bonesPerInstance;
  int last = bonesPerInstance - 1;
  vec4 weights = inBoneWeights;
  weights.w = 1.0 - weights.x - weights.y - weights.z;
  ivec4 firstRows = (ivec4(base) + clamp(inBoneIndices, ivec4(0), ivec4(last))) * 3;
  // Influences after the last non-zero weight are skipped (the CPU reference skips zero weights
  // too). A loop, not branches: llvmpipe runs both sides of a branch, but leaves a loop once every
  // lane is done, and on a GPU a rigid part's vertices all stop after one bone.
  int influences = weights.w != 0.0 ? 4 : weights.z != 0.0 ? 3 : weights.y != 0.0 ? 2 : 1;
  vec4 row0 = vec4(0.0), row1 = vec4(0.0), row2 = vec4(0.0);
  for (int i = 0; i < influences; ++i) {
    int first = firstRows[i];
    row0 += weights[i] * texelFetch(bonePalette, first);
    row1 += weights[i] * texelFetch(bonePalette, first + 1);
    row2 += weights[i] * texelFetch(bonePalette, first + 2);
  }
  vec4 bindPosition = vec4(inPosition, 1.0);
  vec4 skinnedPosition = vec4(dot(row0, bindPosition), dot(row1, bindPosition),
                              dot(row2, bindPosition), 1.0);
  vec3 skinnedNormal =
      vec3(dot(row0.xyz, inNormal), dot(row1.xyz, inNormal), dot(row2.xyz, inNormal));
#endif
  vec4 position = vec4(dot(world0, skinnedPosition), dot(world1, skinnedPosition),
                       dot(world2, skinnedPosition), 1.0);
  worldPosition = position.xyz;
  worldNormal = vec3(dot(world0.xyz, skinnedNormal), dot(world1.xyz, skinnedNormal),
                     dot(world2.xyz, skinnedNormal));
  uv0 = inUv0;
  eyePosition = matVI[3].xyz;
  debugWeight = 0.0;
  gl_Position = matVP * position;
}
