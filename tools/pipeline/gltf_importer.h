#pragma once
// The glTF importer: reads a .gltf or .glb through tinygltf into a RawScene.
//
// Every accessor is decoded with its component type, normalisation, stride and sparse values, and
// every index and byte range is checked against the document first, so a malformed file gives a
// ContentError naming the file and the problem instead of undefined behaviour. Images are decoded
// to RGBA8 by texture_codec.h (their size and data checked first); an image that is missing or
// cannot be decoded becomes a magenta checker and a warning naming it, so the asset still shows and
// the problem is obvious. Things the pipeline ignores (morph targets, non-triangle primitives) are
// recorded as warnings in the result.

#include <cstddef>
#include <cstdint>
#include <string>

#include "tools/pipeline/raw_scene.h"

namespace pipeline {

RawScene ImportGltf(const std::string& path);

// Imports a .gltf or .glb held in memory; `name` is used in errors. External buffers and images
// resolve against `baseDir`; with no baseDir every external reference is refused (for bytes of
// unknown origin, such as a fuzzer's).
RawScene ImportGltfFromMemory(const uint8_t* bytes, size_t size, const std::string& name,
                              const std::string* baseDir = nullptr);

}  // namespace pipeline
