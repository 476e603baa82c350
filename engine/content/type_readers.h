#pragma once
// The type readers: one per content type stored in a model file, each reading the section layout
// of its own version (content_format.h) and validating every count, index and value it reads.
//
// Each reads into the ModelData being built; the model reader calls them in dependency order
// (textures, materials, skeleton, meshes, animations) so that every index can be checked against
// what it refers to.

#include "engine/content/byte_reader.h"
#include "engine/content/model_data.h"

namespace engine {

void ReadTextures(ByteReader& in, ModelData& model);
void ReadMaterials(ByteReader& in, ModelData& model);
void ReadSkeleton(ByteReader& in, AnimatedModelData& skeleton);
void ReadMeshes(ByteReader& in, ModelData& model);
void ReadAnimations(ByteReader& in, AnimatedModelData& skeleton);

}  // namespace engine
