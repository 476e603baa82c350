#pragma once
// The type writers for ModelData: the offline half of the .model format (content_format.h).
//
// WriteModel() emits the header and one section per content type through that type's writer
// (TextureWriter, MaterialWriter, SkeletonWriter, MeshWriter, AnimationWriter, one header each),
// each section with its reader's tag and version, its length and its crc32. WriteModelFile()
// creates the target's folder and writes through engine::WriteFileAtomically, so a failure leaves
// no partial file and keeps the last good one; it throws ContentError naming the file.

#include <cstdint>
#include <string>
#include <vector>

#include "engine/content/model_data.h"
#include "tools/pipeline/mesh_writer.h"

namespace pipeline {

struct WriteOptions {
  MeshCodecs meshCodecs;  // which mesh streams meshoptimizer's codecs may compress
};

std::vector<uint8_t> WriteModel(const engine::ModelData& model, const WriteOptions& options = {});

void WriteModelFile(const std::vector<uint8_t>& bytes, const std::string& path);

}  // namespace pipeline
