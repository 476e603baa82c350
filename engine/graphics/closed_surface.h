#pragma once
// ClosedSurface: whether a triangle list bounds a solid seen from outside, that is, whether every
// edge is shared by exactly two of its triangles, which walk it in opposite directions, and no
// shell (triangles joined through shared vertices) encloses a negative volume, so its front faces,
// counter-clockwise, face out. Vertices are welded by position first, since a UV seam splits a
// vertex without opening the surface.
//
// On such a surface, seen from outside, every back face lies behind a front face, so culling back
// faces changes nothing visible except where skinning folds the surface over itself. An open mesh
// (a cape, a single-layer skirt, a mirrored half) shows its back faces and must be drawn two-sided.
// A mesh turned inside out (a mirroring node baked in without flipping its winding) is closed but
// encloses a negative volume, and is refused: culling would leave only its inside.
// Edges are kept as pairs of welded vertex numbers in one sorted array; nothing is kept afterwards.

#include <cstddef>
#include <cstdint>

#include "engine/content/model_data.h"

namespace engine {

// The edges of the triangles at `indices` (`count` of them, relative to vertex `firstVertex` of
// `model`) that break a closed surface: a directed edge that no other triangle walks back, or that
// two triangles walk the same way, and each edge of a triangle the weld collapses. The indices
// must lie inside the model's vertices (PartInRange).
size_t CountOpenEdges(const ModelData& model, uint32_t firstVertex, const uint32_t* indices,
                      size_t count);

// Whether those triangles form a closed surface that faces outward: some, no open edge, and no
// shell's volume negative.
bool IsClosedSurface(const ModelData& model, uint32_t firstVertex, const uint32_t* indices,
                     size_t count);
// The same for triangles indexing `vertices` directly (a generated mesh's); the indices must lie
// inside them.
bool IsClosedSurface(const SkinnedVertex* vertices, const uint32_t* indices, size_t count);

}  // namespace engine
