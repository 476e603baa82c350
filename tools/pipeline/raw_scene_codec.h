#pragma once
// RawScene codec: a RawScene as bytes, so that an importer running in a child process
// (isolated_import.h) can hand its result to the parent.
//
// Layout, in field order of raw_scene.h: trivially copyable values (numbers, enums, glm vectors
// and matrices, BoneTransform) as their bytes in host order; a string or a vector as a u64 count
// followed by its elements. Both ends are the same executable on the same machine, so the bytes
// are never stored or moved elsewhere. The decoder checks every count against the bytes left, so
// a short or damaged answer is a ContentError naming the file, never an over-read.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "tools/pipeline/raw_scene.h"

namespace pipeline {

std::vector<uint8_t> EncodeRawScene(const RawScene& scene);
RawScene DecodeRawScene(const uint8_t* bytes, size_t size, const std::string& file);

}  // namespace pipeline
