#pragma once
// Triangle order: each mesh part's triangles reordered for the GPU's post-transform vertex cache
// (meshoptimizer's optimizeVertexCache), so that a draw shades each vertex fewer times.
//
// Vertices keep their order and numbering: tests, the teaching views and the pose reports match
// vertices with the source file's by index, and every picture stays the same (up to the order in
// which coincident triangles are drawn). Only the index list of each part changes, and its counts
// do not.

#include "engine/content/model_data.h"

namespace pipeline {

void OptimizeTriangleOrder(engine::ModelData& model, const engine::MeshPart& part);

}  // namespace pipeline
