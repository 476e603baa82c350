#include "tools/pipeline/importer.h"

#include <cctype>

#include "engine/content/content_error.h"
#include "tools/pipeline/assimp_importer.h"
#include "tools/pipeline/gltf_importer.h"

namespace pipeline {
namespace {

// glTF stays the primary importer; Assimp reads the older formats that carry skinned animation.
const Importer kImporters[] = {
    {"gltf", {".glb", ".gltf"}, &ImportGltf},
    {"assimp", {".x", ".fbx", ".dae"}, &ImportWithAssimp},
};

std::string LowerExtension(const std::string& path) {
  const size_t slash = path.find_last_of("/\\");
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string extension = path.substr(dot);
  for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

}  // namespace

const Importer* FindImporter(const std::string& path) {
  const std::string extension = LowerExtension(path);
  for (const Importer& importer : kImporters) {
    for (const char* claimed : importer.extensions) {
      if (extension == claimed) return &importer;
    }
  }
  return nullptr;
}

const Importer& ImporterFor(const std::string& path) {
  if (const Importer* importer = FindImporter(path)) return *importer;
  throw engine::ContentError(
      path, "unsupported source format; the pipeline reads " + SupportedExtensions());
}

std::string SupportedExtensions() {
  std::string list;
  for (const Importer& importer : kImporters) {
    for (const char* claimed : importer.extensions) {
      if (!list.empty()) list += ' ';
      list += claimed;
    }
  }
  return list;
}

}  // namespace pipeline
