#pragma once
// GameComponent and DrawableGameComponent: units of game logic owned by a Game, as in XNA.
//
// A Game updates its enabled components in ascending UpdateOrder and draws its visible drawable
// components in ascending DrawOrder; equal orders keep the order in which they were added.
// Components hold a non-owning pointer back to their game (a GameHost) for its services.

#include "engine/core/game_host.h"
#include "engine/core/game_time.h"

namespace engine {

class GameComponent {
 public:
  explicit GameComponent(GameHost* game) : game_(game) {}
  virtual ~GameComponent() = default;
  GameComponent(const GameComponent&) = delete;
  GameComponent& operator=(const GameComponent&) = delete;

  virtual void Initialize() {}
  virtual void Update(const GameTime& time) {}

  bool Enabled() const { return enabled_; }
  void SetEnabled(bool enabled) { enabled_ = enabled; }
  int UpdateOrder() const { return updateOrder_; }
  void SetUpdateOrder(int order) { updateOrder_ = order; }

  GameHost* GetGame() const { return game_; }
  virtual bool IsDrawable() const { return false; }

 private:
  GameHost* game_;
  bool enabled_ = true;
  int updateOrder_ = 0;
};

class DrawableGameComponent : public GameComponent {
 public:
  using GameComponent::GameComponent;

  virtual void LoadContent() {}
  virtual void UnloadContent() {}
  virtual void Draw(const GameTime& time) {}

  bool Visible() const { return visible_; }
  void SetVisible(bool visible) { visible_ = visible; }
  int DrawOrder() const { return drawOrder_; }
  void SetDrawOrder(int order) { drawOrder_ = order; }

  bool IsDrawable() const override { return true; }

 private:
  bool visible_ = true;
  int drawOrder_ = 0;
};

}  // namespace engine
