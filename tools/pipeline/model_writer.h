#pragma once
// The type writers for ModelData: the offline half of the .model format (content_format.h).
//
// WriteModel() emits the header and one section per content type, each with its own version,
// length and crc32, in the layout the runtime type readers expect. WriteFileAtomically() writes
// bytes to a temporary file in the target's folder and renames it over the target, so a failure
// leaves no partial file and keeps the last good one.

#include <cstdint>
#include <string>
#include <vector>

#include "engine/content/model_data.h"

namespace pipeline {

std::vector<uint8_t> WriteModel(const engine::ModelData& model);

void WriteFileAtomically(const std::vector<uint8_t>& bytes, const std::string& path);

}  // namespace pipeline
