#pragma once
// Mesh levels of detail: coarser index sets of a skinned mesh part, for characters drawn small.
//
// meshoptimizer's simplifier (0.18, Debian's) collapses edges by position alone, so on its own it
// would pull UV seams apart and drag vertices across the regions of different bones, where a
// posed mesh then tears. Here a part's triangles are first split into regions by dominant bone
// (the bone with a triangle's largest summed weight), and each region is simplified on its own
// with its border locked. Region borders stay exactly where they were, so neighbouring regions
// still meet after skinning; UV seams are split vertices, hence open edges, hence borders that
// stay too. The result indexes the part's own vertices (no new ones), relative to its first
// vertex, like the part's indices.

#include <cstdint>
#include <map>
#include <vector>

#include "engine/content/model_data.h"

namespace engine {

// The levels GpuModel builds: level 0 is the part as authored; level l keeps about
// kLodTriangleRatio[l] of its triangles where the locked borders allow. The last level, for
// characters a few dozen pixels tall, simplifies the part as one region (seams still locked):
// bone regions' borders would keep most of its triangles, and a tear there is under a pixel.
constexpr int kLodLevels = 3;
constexpr float kLodTriangleRatio[kLodLevels] = {1.0f, 0.4f, 0.15f};
constexpr bool kLodKeepsBoneRegions[kLodLevels] = {true, true, false};

// The simplified indices of `part` at `triangleRatio` of its triangles, within dominant-bone
// regions when `boneRegions`. `maxError` is the largest deviation allowed, relative to the part's
// size (meshoptimizer's relative error).
std::vector<uint32_t> SimplifyPart(const ModelData& model, const MeshPart& part,
                                   float triangleRatio, bool boneRegions = true,
                                   float maxError = 0.05f);

// The dominant bone of each of the part's triangles, the regions SimplifyPart keeps apart.
std::vector<int> TriangleRegions(const ModelData& model, const MeshPart& part);

// The part's triangles (their indices) grouped by TriangleRegions, keyed by bone.
std::map<int, std::vector<uint32_t>> IndicesByRegion(const ModelData& model, const MeshPart& part);

// Whether the part's index and vertex ranges, and its indices, lie inside the model, so that it
// can be simplified.
bool PartInRange(const ModelData& model, const MeshPart& part);

// The part's indices at `level` (0 to kLodLevels - 1): the authored ones at level 0, otherwise
// SimplifyPart with that level's ratio and regions. The part must be in range.
std::vector<uint32_t> PartAtLod(const ModelData& model, const MeshPart& part, int level);

}  // namespace engine
