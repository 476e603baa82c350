#version 330 core
// The animated-model effect's vertex stage: bone-palette skinning, as in the chapter.
//
// Each vertex names four bones and their weights; the fourth weight is recomputed as one minus the
// other three so the blend always sums to one. The four palette matrices are blended into one
// matrix, which transforms both the position and the normal. The palette lives in a texture buffer
// as affine rows (three RGBA32F texels per bone, the top three rows of its matrix; the last row of
// a bone transform is always 0, 0, 0, 1), so its size is bounded by MAX_BONES from the engine, not
// by the uniform space that limited shader model 2.0 to 58 matrices. Blending three rows instead of
// four columns saves a quarter of the fetches and of the blend arithmetic, and influences after
// the last non-zero weight are not fetched at all.

uniform mat4 matW;    // world
uniform mat4 matVI;   // view inverse: its last column is the eye position
uniform mat4 matWVP;  // world * view * projection
uniform samplerBuffer bonePalette;
uniform int paletteBase;  // first bone of this draw's palette in the buffer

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

uniform int debugBone;  // the bone whose influence the weight heatmap shows; -1 when off

int FirstRow(int bone) { return (paletteBase + clamp(bone, 0, MAX_BONES - 1)) * 3; }

void main() {
  vec4 weights = inBoneWeights;
  weights.w = 1.0 - weights.x - weights.y - weights.z;
  // Influences after the last non-zero weight are skipped, as the CPU reference skips zero
  // weights. A GPU leaves the loop early when a whole group of vertices is done; llvmpipe unrolls
  // it and runs all four (docs/crowds.md), which is why the crowd's stage has fixed-width variants.
  int influences = weights.w != 0.0 ? 4 : weights.z != 0.0 ? 3 : weights.y != 0.0 ? 2 : 1;
  vec4 row0 = vec4(0.0), row1 = vec4(0.0), row2 = vec4(0.0);
  for (int i = 0; i < influences; ++i) {
    int first = FirstRow(inBoneIndices[i]);
    row0 += weights[i] * texelFetch(bonePalette, first);
    row1 += weights[i] * texelFetch(bonePalette, first + 1);
    row2 += weights[i] * texelFetch(bonePalette, first + 2);
  }
  vec4 position = vec4(inPosition, 1.0);
  vec4 skinnedPosition = vec4(dot(row0, position), dot(row1, position), dot(row2, position), 1.0);
  vec3 skinnedNormal =
      vec3(dot(row0.xyz, inNormal), dot(row1.xyz, inNormal), dot(row2.xyz, inNormal));

  worldPosition = (matW * skinnedPosition).xyz;
  worldNormal = mat3(matW) * skinnedNormal;
  uv0 = inUv0;
  eyePosition = matVI[3].xyz;
  debugWeight = 0.0;
  for (int i = 0; i < 4; ++i) {
    if (inBoneIndices[i] == debugBone) debugWeight += weights[i];
  }
  gl_Position = matWVP * skinnedPosition;
}
