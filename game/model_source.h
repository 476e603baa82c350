#pragma once
// Model source: where the game's character comes from.
//
// No path: the project's own hero, compiled at build time into the content directory and read
// through the ContentManager. That directory is share/walker/content beside the executable's bin/
// when installed (cmake --install), else the build's content folder. A .glb/.gltf path: compiled on
// the fly by the content pipeline (the same code contentc runs). Any other path: read as a compiled
// .model file. Errors throw with a message naming the file and the problem.

#include <memory>
#include <string>

#include "engine/content/model_data.h"

namespace walker {

struct CharacterModel {
  std::shared_ptr<const engine::ModelData> data;
  std::string sourceName;      // for messages and the window title
  bool isDefaultHero = false;  // the hero's clips have known ground speeds
};

CharacterModel LoadCharacterModel(const std::string& path);

// The compiled default content: installed beside the executable, or the build's.
std::string DefaultContentDirectory();

}  // namespace walker
