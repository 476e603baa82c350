#version 330 core
// The instanced skinned effect's vertex stage: one draw covers every character of a crowd.
//
// gl_InstanceID + firstInstance picks the character (a pass draws a range of the frame's
// instances). Its palette is bonesPerInstance matrices starting at matrix
// instance * bonesPerInstance of the bonePalette texture buffer, and its world matrix is
// matrix instance of the instanceWorlds texture buffer; each matrix is three RGBA32F texels,
// its top three rows (the last row of an affine transform is 0, 0, 0, 1).
//
// SKIN_INFLUENCES (1, 2 or 4) is the blend width of the variant, chosen per mesh part by the effect
// (engine/graphics/skin_influences.h): 4 is the single-character shader's blend (four bones' rows,
// the fourth weight recomputed so the weights sum to one); 2 and 1 serve parts whose further
// weights are all exactly zero, so they give the four-bone result while fetching fewer rows. The
// width is a compile-time constant because a software rasterizer runs every unrolled influence
// for every vertex: a loop that stops early costs as much as four bones, and one it cannot unroll
// costs more (measured, docs/crowds.md).
// Compiled with PASS_THROUGH defined it skips the palette and uses the bind pose, the baseline
// the skinning cost is measured against: same vertex format, same world-matrix fetch and
// transform, same outputs (those animated_model.frag reads).

#ifndef SKIN_INFLUENCES
#define SKIN_INFLUENCES 4
#endif

uniform mat4 matVP;  // view * projection
uniform mat4 matVI;  // view inverse: its last column is the eye position
uniform samplerBuffer bonePalette;
uniform samplerBuffer instanceWorlds;
uniform int bonesPerInstance;
uniform int firstInstance;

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
  int instance = gl_InstanceID + firstInstance;
  int worldRow = instance * 3;
  vec4 world0 = texelFetch(instanceWorlds, worldRow);
  vec4 world1 = texelFetch(instanceWorlds, worldRow + 1);
  vec4 world2 = texelFetch(instanceWorlds, worldRow + 2);
#ifdef PASS_THROUGH
  vec4 skinnedPosition = vec4(inPosition, 1.0);
  vec3 skinnedNormal = inNormal;
#else
  int base = instance * bonesPerInstance;
  int last = bonesPerInstance - 1;
  ivec4 firstRows = (ivec4(base) + clamp(inBoneIndices, ivec4(0), ivec4(last))) * 3;
#if SKIN_INFLUENCES == 1
  // Every vertex of the part hangs on one bone with weight exactly 1.
  vec4 row0 = texelFetch(bonePalette, firstRows.x);
  vec4 row1 = texelFetch(bonePalette, firstRows.x + 1);
  vec4 row2 = texelFetch(bonePalette, firstRows.x + 2);
#else
  vec4 weights = inBoneWeights;
#if SKIN_INFLUENCES == 4
  weights.w = 1.0 - weights.x - weights.y - weights.z;
#endif
  vec4 row0 = vec4(0.0), row1 = vec4(0.0), row2 = vec4(0.0);
  for (int i = 0; i < SKIN_INFLUENCES; ++i) {
    int first = firstRows[i];
    row0 += weights[i] * texelFetch(bonePalette, first);
    row1 += weights[i] * texelFetch(bonePalette, first + 1);
    row2 += weights[i] * texelFetch(bonePalette, first + 2);
  }
#endif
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
