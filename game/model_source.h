#pragma once
// Model source: where the game's character comes from.
//
// No path: the project's own hero, compiled at build time into the content directory and read
// through the game's ContentManager (a service; its root is share/walker/content beside the
// executable's bin/ when installed with cmake --install, else the build's content folder). A source
// path (.glb, .gltf, .x, .fbx, .dae): compiled by the content pipeline (the same code contentc
// runs) into the model cache on the first run and loaded from there on later ones (model_cache.h),
// or compiled in memory when the cache is off. Any other path: read as a compiled .model file.
// Errors throw with a message naming the file and the problem.

#include <memory>
#include <string>

#include "engine/content/content_manager.h"
#include "engine/content/model_data.h"

namespace walker {

struct CharacterModel {
  std::shared_ptr<const engine::ModelData> data;
  std::string sourceName;      // for messages and the window title
  bool isDefaultHero = false;  // the hero's clips have known ground speeds
  std::string cachePath;       // the compiled cache entry of a source, when there is one
  bool fromCache = false;      // loaded from an existing cache entry rather than compiled
};

// `content` serves the default hero; `useCache` sends a source through the model cache.
CharacterModel LoadCharacterModel(const std::string& path, engine::ContentManager& content,
                                  bool useCache);

// The compiled default content: installed beside the executable, or the build's.
std::string DefaultContentDirectory();

}  // namespace walker
