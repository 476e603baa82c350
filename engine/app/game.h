#pragma once
// Game: the XNA-style application object that owns the loop, the graphics device, the services and
// the components.
//
// Run() creates the device, then calls Initialize, LoadContent, the Update/Draw loop and
// UnloadContent. Time comes only from the loop: a StepTimer turns wall-clock time into fixed steps
// (or one variable step per frame). In lockstep mode each frame runs exactly one fixed step
// whatever the wall clock says, which makes headless runs reproducible. Components are kept sorted
// by UpdateOrder and DrawOrder with an allocation-free insertion sort each frame.

#include <memory>
#include <string>
#include <vector>

#include "engine/core/frame_stats.h"
#include "engine/core/game_component.h"
#include "engine/core/game_host.h"
#include "engine/core/game_time.h"
#include "engine/core/step_timer.h"
#include "engine/graphics/graphics_device.h"

namespace engine {

struct GameSettings {
  DeviceSettings device;
  StepTimerSettings timing;
  bool lockstep = false;       // one fixed step per frame, ignoring the wall clock
  long long maxUpdates = -1;   // exit after this many updates (-1: run until Exit())
  std::string screenshotPath;  // if set, the last frame is written here as PNG
};

class Game : public GameHost {
 public:
  explicit Game(GameSettings settings);
  virtual ~Game();
  Game(const Game&) = delete;
  Game& operator=(const Game&) = delete;

  // Runs the game to the end; returns the process exit code. Errors are reported on stderr.
  int Run();
  void Exit() { exitRequested_ = true; }

  // Components: the game owns them; they are updated and drawn in order.
  template <typename T, typename... Args>
  T* AddComponent(Args&&... args) {
    auto component = std::make_unique<T>(this, std::forward<Args>(args)...);
    T* raw = component.get();
    AddComponent(std::move(component));
    return raw;
  }
  void AddComponent(std::unique_ptr<GameComponent> component);
  const std::vector<GameComponent*>& Components() const { return updateList_; }

  GraphicsDevice& Device() { return *device_; }
  bool HasDevice() const { return device_ != nullptr; }
  const GameSettings& Settings() const { return settings_; }
  const GameTime& Time() const { return time_; }
  long long UpdateCount() const { return updateCount_; }
  const FrameStats& FrameTimes() const { return frameTimes_; }
  const FrameStats& UpdateTimes() const { return updateTimes_; }

  // The loop's stages. Overrides call the base to reach the components. Update and Draw are public
  // so tests can drive a game without a device or a clock.
  virtual void Initialize();
  virtual void LoadContent();
  virtual void Update(const GameTime& time);
  virtual void Draw(const GameTime& time);
  virtual void UnloadContent();

  // One frame of the loop: wall time -> steps -> Update calls -> one Draw.
  void Tick();

 protected:
  // Called after the last frame's Draw and before the device goes away; the default writes the
  // screenshot when one was asked for.
  virtual void OnExit();
  GameSettings settings_;

 private:
  void SortComponents();

  std::unique_ptr<GraphicsDevice> device_;
  std::vector<std::unique_ptr<GameComponent>> owned_;
  std::vector<GameComponent*> updateList_;
  std::vector<DrawableGameComponent*> drawList_;
  StepTimer timer_;
  GameTime time_;
  FrameStats frameTimes_;
  FrameStats updateTimes_;
  long long updateCount_ = 0;
  double lastClock_ = 0.0;
  bool exitRequested_ = false;
  bool initialized_ = false;
};

}  // namespace engine
