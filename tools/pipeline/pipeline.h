#pragma once
// The content pipeline's entry points, for contentc and for the game's on-the-fly compile.
//
// CompileModel() picks the importer by file extension (importer.h: .gltf/.glb through tinygltf,
// .x/.fbx/.dae through Assimp), runs it and the AnimatedModelProcessor and returns the ModelData
// (the same data a compiled file reads back to), naming the importer in ModelData::importer.
// BuildModelFile() also writes it through the type writers, checks that the bytes read back, and
// replaces OUT atomically. Both throw engine::ContentError naming the file and the problem;
// warnings go to `warnings` when given.

#include <string>
#include <vector>

#include "engine/content/model_data.h"

namespace pipeline {

engine::ModelData CompileModel(const std::string& inputPath,
                               std::vector<std::string>* warnings = nullptr);

void BuildModelFile(const std::string& inputPath, const std::string& outputPath,
                    std::vector<std::string>* warnings = nullptr);

}  // namespace pipeline
