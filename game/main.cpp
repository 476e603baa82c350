// walker: the demo game. See --help and README.md.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/core/staged_file.h"
#include "engine/core/steady_heap.h"
#include "engine/input/input_script.h"
#include "game/collision_world.h"
#include "game/options.h"
#include "game/walker_game.h"
#include "game/world_json.h"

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
  // A headless run with no --frames still ends: after two seconds of game time, or after the step
  // that holds its input script's last entry (a replayed record plays to its end).
  if (options->game.device.headless && options->game.maxUpdates < 0) {
    const double step = options->game.timing.targetElapsed;
    long long steps = static_cast<long long>(std::ceil(2.0 / step - 1e-9));
    try {
      if (!options->inputScript.empty()) {
        const double end = engine::InputScript::FromArgument(options->inputScript).EndTime();
        steps = std::max(steps, static_cast<long long>(std::floor(end / step + 1e-9)) + 1);
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "walker: %s\n", e.what());
      return 2;
    }
    options->game.maxUpdates = steps;
  }
  walker::WalkerGame game(*options);
  return game.Run();
}
