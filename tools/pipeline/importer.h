#pragma once
// Importer: one way of reading a source model file into the shared RawScene.
//
// Each importer is a name (shown by `contentc dump`), the lower-case file extensions it claims and
// its import function. Everything after the RawScene (processor, type writers, runtime) is shared,
// so an importer's quirks must be resolved inside it. FindImporter() picks by extension, ignoring
// case; ImporterFor() does the same but throws a ContentError naming the file and the extensions
// that are understood.

#include <initializer_list>
#include <string>

#include "tools/pipeline/raw_scene.h"

namespace pipeline {

struct Importer {
  const char* name;
  std::initializer_list<const char*> extensions;  // with the dot, lower case
  RawScene (*import)(const std::string& path);
};

const Importer* FindImporter(const std::string& path);
const Importer& ImporterFor(const std::string& path);

// The extensions every importer claims, as ".glb .gltf ..." for messages and usage text.
std::string SupportedExtensions();

}  // namespace pipeline
