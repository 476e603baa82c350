#pragma once
// ModelCache: `walker --model SOURCE` (a .glb, .gltf, .x, .fbx or .dae) compiled once by the
// content pipeline into a cache, so later runs load the compiled file through a ContentManager
// instead of importing the source again.
//
// An entry is "<cache>/<source stem>-<key>.model". The key is a crc32 over the source's bytes (for
// a .gltf, also the buffer and image files it names; textures that an Assimp format names are not
// followed, so --no-cache is the way after editing only those), the
// file format's and every section's version, and the compile options, so any change there makes a
// new entry; writing one removes the entries of the same stem not written in the last hour. The
// cache folder is $WALKER_CACHE_DIR, else $XDG_CACHE_HOME/walker, else $HOME/.cache/walker. An
// entry that fails to read (cut short, damaged, refused) is compiled again. Without a usable folder
// the source is compiled in memory, as before.

#include <memory>
#include <string>
#include <vector>

#include "engine/content/model_data.h"

namespace walker {

struct CachedModel {
  std::shared_ptr<const engine::ModelData> data;
  std::string cachePath;   // empty when compiled in memory
  bool fromCache = false;  // true when this run loaded an existing entry
};

// The cache folder, or empty when none can be named.
std::string ModelCacheDirectory();

// Compiles or loads `sourcePath` through the cache in `cacheDirectory` (empty: in memory).
// Compiler warnings go to `warnings`. Throws naming the source (or the cache entry) and the
// problem.
CachedModel LoadThroughCache(const std::string& sourcePath, const std::string& cacheDirectory,
                             std::vector<std::string>* warnings);

}  // namespace walker
