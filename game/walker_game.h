#pragma once
// WalkerGame: the playable demo. A third-person character walks, runs and jumps in a small lit
// world: a generated grass ground with props, a sky gradient, ambient light and the chapter's two
// omni lights (a warm key light and a cool light slowly orbiting), and a soft blob shadow under the
// character.
//
// Each update step: input (keyboard/mouse/gamepad, or the --input script through the same path)
// -> CharacterController (camera-relative movement, smooth turning) -> Locomotion (gait clips and
// playback rate from the ground speed) -> AnimatedModel components -> FollowCamera. Draw renders
// the scene (SceneRenderer: shadow pass, main pass) and then what lies over it (DebugOverlay: the
// debug and teaching views, the text, the panel). The game keeps the loop's overrides and wires
// its parts: CharacterRig (the hero's set-up), GameCrowd, the world and its colliders, the camera,
// the teaching view, and the traces and records. Everything per frame works on buffers sized at
// load; text goes through fixed char buffers.

#include <memory>

#include "engine/animation/foot_ik.h"
#include "engine/app/game.h"
#include "engine/content/content_manager.h"
#include "engine/graphics/camera.h"
#include "engine/input/glfw_input.h"
#include "engine/input/input_recorder.h"
#include "engine/input/input_script.h"
#include "engine/input/input_state.h"
#include "game/character_controller.h"
#include "game/character_rig.h"
#include "game/collectibles.h"
#include "game/collision_ground.h"
#include "game/collision_world.h"
#include "game/debug_overlay.h"
#include "game/follow_camera.h"
#include "game/game_crowd.h"
#include "game/locomotion.h"
#include "game/options.h"
#include "game/path_trace.h"
#include "game/scene_renderer.h"
#include "game/teaching_view.h"
#include "game/world.h"

namespace walker {

class WalkerGame : public engine::Game {
 public:
  explicit WalkerGame(const Options& options);
  ~WalkerGame() override;

  void Initialize() override;
  void LoadContent() override;
  void Update(const engine::GameTime& time) override;
  void Draw(const engine::GameTime& time) override;
  void UnloadContent() override;

  const CharacterController& Character() const { return controller_; }
  const CollisionWorld& Collision() const { return collision_; }
  const Locomotion& Gaits() const { return rig_.Gaits(); }
  const engine::FootIk& FootPlacement() const { return rig_.FootPlacement(); }
  engine::InputState& Input() { return input_; }

 private:
  void HandleKeys();
  void HandleViewKeys();  // 1-5 toggle the debug views; Q/E pick the heatmap's bone
  // Mouse, gamepad and Q/E turn and zoom the follow camera, unless the panel has the mouse.
  void OrbitCamera(float dt, bool panelHasMouse);
  void MoveHero(float dt);  // the controller, the gaits and the gems, from this step's input
  void UpdateCamera(float dt);
  void PlaceHero();  // at the origin or --spawn, out of any collider
  void SaveScreenshot();
  void WriteStatsFile();
  glm::mat4 HeroWorld() const { return rig_.World(controller_.Position(), controller_.Heading()); }
  FrameTimings Timings() const { return {FrameTimes().Last(), UpdateTimes().Last()}; }

  Options options_;
  engine::InputState input_;
  engine::InputScript script_;
  std::unique_ptr<engine::GlfwInput> glfwInput_;

  CharacterRig rig_;
  GameCrowd crowd_;  // --crowd N
  CharacterController controller_;
  FollowCamera follow_;
  engine::Camera camera_;

  World world_;
  CollisionWorld collision_;   // built from the world's layout; the controller moves through it
  Collectibles collectibles_;  // the world's gems and the round's clock
  CollisionGround ground_{&collision_};
  PathTrace trace_;
  engine::InputRecorder recorder_;
  engine::ContentManager content_;  // the game's content, registered as a service
  double lastStepEnd_ = 0.0;        // game time at the end of the last update, where a record ends

  SceneRenderer scene_;
  DebugOverlay overlay_;
  TeachingView teaching_;
  ViewChoices choices_;
  bool gamepadActionHeld_ = false;
  bool screenshotRequested_ = false;
  int screenshotCount_ = 0;
};

}  // namespace walker
