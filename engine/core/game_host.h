#pragma once
// GameHost: what a component sees of the game that owns it, the service registry.
//
// engine::Game (engine/app/game.h) is the one GameHost; it adds the loop and the graphics device.
// Components hold a GameHost rather than a Game so that modules below the loop (animation) can
// define components without depending on graphics.

#include "engine/core/game_services.h"

namespace engine {

class GameHost {
 public:
  GameHost(const GameHost&) = delete;
  GameHost& operator=(const GameHost&) = delete;

  GameServices& Services() { return services_; }

 protected:
  GameHost() = default;
  ~GameHost() = default;

 private:
  GameServices services_;
};

}  // namespace engine
