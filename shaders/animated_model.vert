#version 330 core
// The animated-model effect's vertex stage: bone-palette skinning, as in the chapter.
//
// Each vertex names four bones and their weights; the fourth weight is recomputed as one minus the
// other three so the blend always sums to one. The four palette matrices are blended into one
// matrix, which transforms both the position and the normal. The palette lives in a texture buffer
// (four RGBA32F texels per bone, the matrix columns), so its size is bounded by MAX_BONES from the
// engine, not by the uniform space that limited shader model 2.0 to 58 matrices.

uniform mat4 matW;    // world
uniform mat4 matV;    // view
uniform mat4 matVI;   // view inverse: its last column is the eye position
uniform mat4 matWV;   // world * view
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

mat4 PaletteMatrix(int bone) {
  int texel = (paletteBase + clamp(bone, 0, MAX_BONES - 1)) * 4;
  return mat4(texelFetch(bonePalette, texel), texelFetch(bonePalette, texel + 1),
              texelFetch(bonePalette, texel + 2), texelFetch(bonePalette, texel + 3));
}

void main() {
  vec4 weights = inBoneWeights;
  weights.w = 1.0 - weights.x - weights.y - weights.z;
  mat4 skin = weights.x * PaletteMatrix(inBoneIndices.x) + weights.y * PaletteMatrix(inBoneIndices.y) +
              weights.z * PaletteMatrix(inBoneIndices.z) + weights.w * PaletteMatrix(inBoneIndices.w);
  vec4 skinnedPosition = skin * vec4(inPosition, 1.0);
  vec3 skinnedNormal = mat3(skin) * inNormal;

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
