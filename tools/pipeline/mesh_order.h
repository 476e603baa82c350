#pragma once
// Mesh order: each mesh part's triangles reordered for the GPU's post-transform vertex cache
// (meshoptimizer's optimizeVertexCache), so that a draw shades each vertex fewer times, then the
// part's vertices renumbered in the order its triangles first use them (the vertex-fetch order of
// optimizeVertexFetchRemap), so that a draw reads the vertex buffer front to back.
//
// Both stay inside the part: its index and vertex ranges and their counts do not change, and the
// triangles are the same ones. Vertices that no triangle uses keep their relative order after the
// used ones. VertexOrder::kSource skips the renumbering, for tools that report per-vertex results
// in the source file's order (`contentc pose` of a source file, tests that match vertices with the
// source's by index).

#include "engine/content/model_data.h"

namespace pipeline {

enum class VertexOrder { kFetch, kSource };

void OptimizePartOrder(engine::ModelData& model, const engine::MeshPart& part, VertexOrder order);

}  // namespace pipeline
