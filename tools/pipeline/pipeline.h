#pragma once
// The content pipeline's entry points, for contentc and for the game's on-the-fly compile.
//
// CompileModel() picks the importer by file extension (importer.h: .gltf/.glb through tinygltf,
// .x/.fbx/.dae through Assimp), runs it and the AnimatedModelProcessor and returns the ModelData
// (what a compiled file reads back to, except that the file's vertices are quantised:
// engine/content/vertex_quantization.h), naming the importer in ModelData::importer.
// BuildModelFile() also writes it through the type writers, checks that the bytes read back, and
// replaces OUT atomically. Both throw engine::ContentError naming the file and the problem;
// warnings go to `warnings` when given. CompileOptions::keyTolerance sets the key reduction
// (key_reduction.h): a fraction of the model's size, 2e-5 by default, 0 to keep every key.
// CompileOptions::vertexOrder keeps the source's vertex order when kSource (mesh_order.h), and
// CompileOptions::meshCodecs turns on meshoptimizer's mesh codecs in the written file
// (mesh_writer.h).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/content/model_data.h"
#include "tools/pipeline/key_reduction.h"
#include "tools/pipeline/mesh_order.h"
#include "tools/pipeline/mesh_writer.h"

namespace pipeline {

struct CompileOptions {
  float keyTolerance = kDefaultKeyTolerance;
  VertexOrder vertexOrder = VertexOrder::kFetch;
  MeshCodecs meshCodecs;  // BuildModelFile only
};

engine::ModelData CompileModel(const std::string& inputPath,
                               std::vector<std::string>* warnings = nullptr,
                               const CompileOptions& options = {});

// The same compile from bytes in memory (a .gltf's text or a .glb); `name` is used in errors. Any
// external buffer or image reference is refused, so hostile bytes cannot reach the filesystem.
engine::ModelData CompileModelFromMemory(const uint8_t* bytes, size_t size, const std::string& name,
                                         std::vector<std::string>* warnings = nullptr,
                                         const CompileOptions& options = {});

void BuildModelFile(const std::string& inputPath, const std::string& outputPath,
                    std::vector<std::string>* warnings = nullptr,
                    const CompileOptions& options = {});

}  // namespace pipeline
