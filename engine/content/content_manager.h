#pragma once
// ContentManager: loads compiled content by name from a root directory, as XNA's ContentManager
// did.
//
// Load<T>(name) normalises the name (forward slashes, no "./" or empty segments, the type's file
// extension optional), reads "<root>/<name><extension>" through T's ContentTypeReader the first
// time, and returns the cached instance on every later call. Unload() drops the cache; assets stay
// alive while a caller still holds them. Loading is not meant for per-frame paths.

#include <memory>
#include <string>
#include <string_view>
#include <typeindex>
#include <unordered_map>

#include "engine/content/content_error.h"
#include "engine/content/model_data.h"
#include "engine/content/model_reader.h"

namespace engine {

// One reader per content type; each names its file extension. Specialise for new types.
template <typename T>
struct ContentTypeReader;

template <>
struct ContentTypeReader<ModelData> {
  static constexpr const char* kExtension = kModelExtension;
  static std::shared_ptr<const ModelData> Read(const std::string& path) {
    return std::make_shared<const ModelData>(ReadModelFile(path));
  }
};

class ContentManager {
 public:
  explicit ContentManager(std::string rootDirectory);

  const std::string& RootDirectory() const { return root_; }

  template <typename T>
  std::shared_ptr<const T> Load(std::string_view name) {
    using Reader = ContentTypeReader<T>;
    std::string key = NormalizeName(name, Reader::kExtension);
    auto found = cache_.find(key);
    if (found != cache_.end()) {
      if (found->second.type != std::type_index(typeid(T))) {
        throw ContentError(PathOf(key, Reader::kExtension),
                           "already loaded as another content type");
      }
      return std::static_pointer_cast<const T>(found->second.asset);
    }
    std::shared_ptr<const T> asset = Reader::Read(PathOf(key, Reader::kExtension));
    cache_.emplace(key, Entry{std::type_index(typeid(T)), asset});
    return asset;
  }

  void Unload() { cache_.clear(); }
  size_t LoadedCount() const { return cache_.size(); }

  // "./chars\\hero.model" -> "chars/hero" for extension ".model". Throws on an empty name.
  static std::string NormalizeName(std::string_view name, std::string_view extension);

 private:
  struct Entry {
    std::type_index type;
    std::shared_ptr<const void> asset;
  };

  std::string PathOf(const std::string& key, const char* extension) const;

  std::string root_;
  std::unordered_map<std::string, Entry> cache_;
};

}  // namespace engine
