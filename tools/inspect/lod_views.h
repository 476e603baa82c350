#pragma once
// LOD views: a model's level of detail, and the dominant-bone regions of its triangles, each as a
// ModelData of its own, so the pictures of the coarser levels go through the same renderer as the
// authored model (the levels' close-ups in docs/frame-rate.md).
//
// Both keep the model's vertices, skeleton and clips as they are and only replace the index array
// and the parts. ModelAtLod gives each part the indices the runtime draws at that level
// (engine::PartAtLod, mesh_lod.h), with its own material. RegionModel splits each part into one
// part per dominant bone of its triangles (engine::TriangleRegions, the rule that splits a part
// before simplifying), each drawn untextured in a colour of that bone, so region borders show as
// colour edges.
#include "engine/content/model_data.h"

namespace inspect {

// Throws std::runtime_error when a part's ranges or indices lie outside the model.
engine::ModelData ModelAtLod(const engine::ModelData& model, int level);
engine::ModelData RegionModel(const engine::ModelData& model);

// The colour RegionModel gives `bone`'s region: consecutive bones (often parent and child) get
// hues far apart.
glm::vec3 RegionColor(int bone);

}  // namespace inspect
