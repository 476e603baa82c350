// walker: the demo game. See --help and README.md.

#include <cstdio>

#include "engine/content/image.h"
#include "engine/core/steady_heap.h"
#include "game/collision_world.h"
#include "game/options.h"
#include "game/walker_game.h"

int main(int argc, char** argv) {
  engine::KeepFreedMemoryInProcess();  // steady frame times under drivers that allocate per draw
  std::string error;
  auto options = walker::ParseOptions(argc, argv, &error);
  if (!options) {
    std::fprintf(stderr, "walker: %s\n%s", error.c_str(), walker::UsageText().c_str());
    return 2;
  }
  if (options->showHelp) {
    std::fputs(walker::UsageText().c_str(), stdout);
    return 0;
  }
  if (!options->worldJsonPath.empty()) {
    // The world's colliders need no window or GL: written straight from the layout.
    try {
      const walker::WorldLayout layout = walker::MakeWorldLayout();
      walker::CollisionWorld world;
      world.Build(layout, walker::kWorldHalfSize);
      const std::string json = walker::WorldJson(world, layout.collectibles) + "\n";
      engine::WriteFileAtomically(options->worldJsonPath, json.data(), json.size());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "walker: %s\n", e.what());
      return 1;
    }
    std::printf("wrote %s\n", options->worldJsonPath.c_str());
    return 0;
  }
  // A headless run with no --frames still ends: two seconds of game time.
  if (options->game.device.headless && options->game.maxUpdates < 0) {
    options->game.maxUpdates = static_cast<long long>(2.0 / options->game.timing.targetElapsed);
  }
  walker::WalkerGame game(*options);
  return game.Run();
}
