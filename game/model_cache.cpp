#include "game/model_cache.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <system_error>

#include "engine/content/content_error.h"
#include "engine/content/content_format.h"
#include "engine/content/content_manager.h"
#include "engine/content/crc32.h"
#include "tools/pipeline/pipeline.h"

namespace walker {
namespace fs = std::filesystem;
namespace {

uint32_t Fold(uint32_t crc, const void* bytes, size_t size) {
  std::vector<uint8_t> buffer(sizeof(crc) + size);
  std::copy_n(reinterpret_cast<const uint8_t*>(&crc), sizeof(crc), buffer.begin());
  std::copy_n(static_cast<const uint8_t*>(bytes), size, buffer.begin() + sizeof(crc));
  return engine::Crc32(buffer.data(), buffer.size());
}

uint32_t SourceKey(const std::string& sourcePath, const pipeline::CompileOptions& options) {
  std::ifstream file(sourcePath, std::ios::binary);
  if (!file) throw engine::ContentError(sourcePath, "cannot open the file");
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(file)),
                                   std::istreambuf_iterator<char>());
  uint32_t key = engine::Crc32(bytes.data(), bytes.size());
  // Everything that shapes the compiled bytes besides the source.
  namespace format = engine::content_format;
  const uint32_t versions[] = {format::kFormatVersion,   format::kModelTypeVersion,
                               format::kMeshVersion,     format::kMaterialVersion,
                               format::kTextureVersion,  format::kSkeletonVersion,
                               format::kAnimationVersion};
  key = Fold(key, versions, sizeof(versions));
  key = Fold(key, &options.keyTolerance, sizeof(options.keyTolerance));
  const uint8_t layout[] = {uint8_t(options.vertexOrder), uint8_t(options.meshCodecs.vertex),
                            uint8_t(options.meshCodecs.index)};
  key = Fold(key, layout, sizeof(layout));
  // A .gltf names its buffers and images: they are part of the source.
  std::string extension = fs::path(sourcePath).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".gltf") {
    const std::string text(bytes.begin(), bytes.end());
    for (size_t at = text.find("\"uri\""); at != std::string::npos;
         at = text.find("\"uri\"", at + 5)) {
      const size_t open = text.find('"', text.find(':', at + 5));
      const size_t close = open == std::string::npos ? open : text.find('"', open + 1);
      if (close == std::string::npos) break;
      const std::string uri = text.substr(open + 1, close - open - 1);
      if (uri.rfind("data:", 0) == 0) continue;
      std::ifstream referenced(fs::path(sourcePath).parent_path() / uri, std::ios::binary);
      const std::vector<uint8_t> contents((std::istreambuf_iterator<char>(referenced)),
                                          std::istreambuf_iterator<char>());
      const uint32_t crc = engine::Crc32(contents.data(), contents.size());
      key = Fold(key, uri.data(), uri.size());
      key = Fold(key, &crc, sizeof(crc));
    }
  }
  return key;
}

void RemoveOlderEntries(const fs::path& directory, const std::string& stem,
                        const std::string& keep) {
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(directory, error)) {
    const std::string name = entry.path().filename().string();
    // "<stem>-<8 hex digits>.model"
    if (name == keep || name.size() != stem.size() + 15 ||
        name.compare(0, stem.size(), stem) != 0 || name[stem.size()] != '-' ||
        entry.path().extension() != engine::kModelExtension) {
      continue;
    }
    // An entry written in the last hour may be another run's that is about to load it.
    const auto written = entry.last_write_time(error);
    if (!error && fs::file_time_type::clock::now() - written > std::chrono::hours(1)) {
      fs::remove(entry.path(), error);
    }
  }
}

}  // namespace

std::string ModelCacheDirectory() {
  if (const char* dir = std::getenv("WALKER_CACHE_DIR"); dir && *dir) return dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) {
    return (fs::path(xdg) / "walker").string();
  }
  if (const char* home = std::getenv("HOME"); home && *home) {
    return (fs::path(home) / ".cache" / "walker").string();
  }
  return std::string();
}

CachedModel LoadThroughCache(const std::string& sourcePath, const std::string& cacheDirectory,
                             std::vector<std::string>* warnings) {
  CachedModel model;
  const pipeline::CompileOptions options;
  std::error_code error;
  // Anything but a readable regular file goes straight to the pipeline, whose errors name it.
  if (cacheDirectory.empty() || !fs::is_regular_file(sourcePath, error) ||
      (fs::create_directories(cacheDirectory, error), error)) {
    model.data =
        std::make_shared<const engine::ModelData>(pipeline::CompileModel(sourcePath, warnings));
    return model;
  }
  char key[16];
  std::snprintf(key, sizeof(key), "%08x", SourceKey(sourcePath, options));
  const std::string stem = fs::path(sourcePath).stem().string();
  const std::string name = stem + "-" + key;
  model.cachePath = (fs::path(cacheDirectory) / (name + engine::kModelExtension)).string();
  engine::ContentManager content(cacheDirectory);
  if (fs::exists(model.cachePath, error)) {
    try {
      model.data = content.Load<engine::ModelData>(name);
      model.fromCache = true;
      return model;
    } catch (const engine::ContentError& damaged) {
      if (warnings) warnings->push_back(std::string(damaged.what()) + "; compiling it again");
    }
  }
  pipeline::BuildModelFile(sourcePath, model.cachePath, warnings, options);
  model.data = content.Load<engine::ModelData>(name);
  RemoveOlderEntries(cacheDirectory, stem, name + engine::kModelExtension);
  return model;
}

}  // namespace walker
