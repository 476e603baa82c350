#include "game/model_source.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "engine/content/content_manager.h"
#include "engine/content/model_reader.h"
#ifdef WALKER_HAS_PIPELINE
#include "game/model_cache.h"
#endif

namespace walker {
namespace {

bool EndsWith(const std::string& text, const char* suffix) {
  const std::string s(suffix);
  if (text.size() < s.size()) return false;
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = text[text.size() - s.size() + i];
    if ((c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c) != s[i]) return false;
  }
  return true;
}

}  // namespace

std::string DefaultContentDirectory() {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    const std::filesystem::path installed =
        exe.parent_path().parent_path() / "share" / "walker" / "content";
    if (std::filesystem::is_directory(installed, error)) return installed.string();
  }
  return WALKER_CONTENT_DIR;
}

CharacterModel LoadCharacterModel(const std::string& path, engine::ContentManager& content,
                                  bool useCache) {
  CharacterModel model;
  if (path.empty()) {
    model.data = content.Load<engine::ModelData>("hero");
    model.sourceName = "hero";
    model.isDefaultHero = true;
    return model;
  }
  model.sourceName = path;
  if (EndsWith(path, ".glb") || EndsWith(path, ".gltf") || EndsWith(path, ".x") ||
      EndsWith(path, ".fbx") || EndsWith(path, ".dae")) {
#ifdef WALKER_HAS_PIPELINE
    std::vector<std::string> warnings;
    const CachedModel cached =
        LoadThroughCache(path, useCache ? ModelCacheDirectory() : std::string(), &warnings);
    for (const std::string& warning : warnings)
      std::fprintf(stderr, "%s: warning: %s\n", path.c_str(), warning.c_str());
    model.data = cached.data;
    model.cachePath = cached.cachePath;
    model.fromCache = cached.fromCache;
    return model;
#else
    throw std::runtime_error(path + ": this build has no content pipeline to compile sources; " +
                             "compile it with contentc first");
#endif
  }
  model.data = std::make_shared<const engine::ModelData>(engine::ReadModelFile(path));
  return model;
}

}  // namespace walker
