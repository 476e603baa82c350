#pragma once
// Skin influences: how many palette matrices the skinning vertex stage has to blend for a vertex,
// and the blend width a whole mesh part needs.
//
// A vertex carries four bone indices and four weights; like the CPU reference (cpu_skinning.h),
// the shaders recompute the fourth weight as 1 - x - y - z so the weights always sum to one. A
// vertex's influence count is one past its last non-zero weight under that rule: 1 for a vertex
// bound to one bone with weight exactly 1, 4 whenever the recomputed fourth weight is not exactly
// zero. A part's blend width is the largest count among its vertices, rounded up to one of the
// instanced effect's shader variants (1, 2 or 4 bones, as XNA's SkinnedEffect offered). A variant
// narrower than 4 gives the same result as the four-bone blend for that part's vertices, because
// every weight it leaves out is exactly zero. On a rigid part (every vertex on one bone, common in
// mechanical models) the one-bone variant fetches a third of the palette rows of the four-bone
// one, which matters on a software rasterizer that runs every unrolled influence in full.

#include <cstdint>

#include "engine/content/model_data.h"

namespace engine {

// The blend widths the instanced effect compiles, narrowest first.
constexpr int kSkinVariants[] = {1, 2, 4};

// 1 to 4: influences up to and including the last non-zero weight, fourth weight recomputed.
int VertexInfluences(const SkinnedVertex& vertex);

// The narrowest variant in kSkinVariants that blends every influence of the vertices the part's
// indices name (firstVertex + index, as the draw reads them); 4 when an index or the index range
// leaves the model, so a malformed part is drawn with the full blend and nothing is read out of
// bounds here.
int PartSkinVariant(const ModelData& model, const MeshPart& part);

}  // namespace engine
