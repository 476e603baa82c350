#pragma once
// The glTF importer: reads a .gltf or .glb through tinygltf into a RawScene.
//
// Every accessor is decoded with its component type, normalisation, stride and sparse values, and
// every index and byte range is checked against the document first, so a malformed file gives a
// ContentError naming the file and the problem instead of undefined behaviour. Images are decoded
// to RGBA8 with stb_image. Things the pipeline ignores (morph targets, non-triangle primitives)
// are recorded as warnings in the result.

#include <string>

#include "tools/pipeline/raw_scene.h"

namespace pipeline {

RawScene ImportGltf(const std::string& path);

}  // namespace pipeline
