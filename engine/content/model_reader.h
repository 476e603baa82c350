#pragma once
// The ModelData type reader: turns the bytes of a compiled .model file back into a ModelData.
//
// ReadModel() checks the container (content_file.h), then runs the type readers (TextureReader,
// MaterialReader, SkeletonReader, MeshReader, AnimationReader: one header each, paired with the
// pipeline's writers) in dependency order, so each index can be checked against what it refers to.
// Any problem raises ContentError naming the file, the problem and the byte offset; a corrupt or
// hostile file never reads out of bounds.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "engine/content/model_data.h"

namespace engine {

constexpr const char* kModelExtension = ".model";

ModelData ReadModel(const uint8_t* data, size_t size, const std::string& file);

// Reads a .model from any path (e.g. the game's --model FILE.model).
ModelData ReadModelFile(const std::string& path);

}  // namespace engine
