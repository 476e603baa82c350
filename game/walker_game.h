#pragma once
// WalkerGame: the playable demo. A third-person character walks, runs and jumps in a small lit
// world: a generated grass ground with props, a sky gradient, ambient light and the chapter's two
// omni lights (a warm key light and a cool light slowly orbiting), and a soft blob shadow under the
// character.
//
// Each update step: input (keyboard/mouse/gamepad, or the --input script through the same path)
// -> CharacterController (camera-relative movement, smooth turning) -> Locomotion (gait clips and
// playback rate from the ground speed) -> AnimatedModel components -> FollowCamera. Draw renders
// the sky, the world, shadows, the skinned characters, the debug views and the text overlay.
// Everything per frame works on buffers sized at load; text goes through fixed char buffers.

#include <memory>
#include <vector>

#include "engine/animation/animated_model.h"
#include "engine/animation/clip_bounds.h"
#include "engine/animation/crowd.h"
#include "engine/animation/crowd_workers.h"
#include "engine/animation/foot_ik.h"
#include "engine/app/game.h"
#include "engine/core/frame_stats.h"
#include "engine/graphics/animated_model_effect.h"
#include "engine/graphics/blob_shadow.h"
#include "engine/graphics/camera.h"
#include "engine/graphics/debug_draw.h"
#include "engine/graphics/gpu_model.h"
#include "engine/graphics/instanced_model_effect.h"
#include "engine/graphics/scene_lights.h"
#include "engine/graphics/shadow_map.h"
#include "engine/graphics/sky_gradient.h"
#include "engine/graphics/static_model_effect.h"
#include "engine/graphics/text_overlay.h"
#include "engine/input/glfw_input.h"
#include "engine/input/input_recorder.h"
#include "engine/input/input_script.h"
#include "engine/input/input_state.h"
#include "game/character_controller.h"
#include "game/follow_camera.h"
#ifdef WALKER_HAS_IMGUI
#include "game/imgui_layer.h"
#endif
#include "game/collectibles.h"
#include "game/collision_ground.h"
#include "game/collision_world.h"
#include "game/crowd_culling.h"
#include "game/locomotion.h"
#include "game/model_source.h"
#include "game/options.h"
#include "game/path_trace.h"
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
  const Locomotion& Gaits() const { return locomotion_; }
  const engine::FootIk& FootPlacement() const { return footIk_; }
  engine::InputState& Input() { return input_; }

 private:
  void HandleKeys();
  void UpdateCamera(float dt);
  // Stages the hero's and the teaching twin's palettes and uploads them, once per frame.
  void StageCharacterPalettes();
  // One character with the staged palette that starts at `paletteBase`.
  void DrawCharacter(int paletteBase, const glm::mat4& world, const engine::Camera& camera);
  // The hero, its teaching twin, and the crowd members this pass draws (CrowdCulling's ranges of
  // this frame's upload, one per level of detail).
  void DrawCharacters(const engine::Camera& camera, bool shadowPass);
  // The key light's view of the scene, centred on the character.
  engine::Camera LightCamera() const;
  void DrawSkeleton(const engine::AnimatedModel& model, const glm::mat4& world);
  void DrawFootIk();  // view 5: the ground rays, the ankle targets and the knee planes
  void BindFootIk();  // finds or takes the legs; without them the hero plays without IK
  void DrawOverlay();
  void DrawGemCounter();  // top centre: gems taken, the clock, the finish message
  void DrawStatusText();
  void UpdateTitle();
  void BuildPanel();
  void StartBrowsing(int clip);  // plays `clip` in place; -1 returns to gameplay
  const char* ModeName() const;  // "pose", "browse" or the gait
  void PlaceHero();              // at the origin or --spawn, out of any collider
  void WriteStatsFile();
  glm::mat4 CharacterWorld(const glm::vec3& position, float heading) const;

  Options options_;
  engine::InputState input_;
  engine::InputScript script_;
  std::unique_ptr<engine::GlfwInput> glfwInput_;

  CharacterModel model_;
  float modelScale_ = 1.0f;  // model units to metres
  float modelLift_ = 0.0f;   // puts the bind pose's lowest point on the ground
  int pelvisBone_ = 0;       // the bone the blob shadow follows
  float pelvisRestHeight_ = 0.0f;
  engine::AnimatedModel* animation_ = nullptr;
  // --crowd N: N characters sharing the model, posed by a two-thread update and drawn instanced.
  std::unique_ptr<engine::Crowd> crowd_;
  std::unique_ptr<engine::CrowdWorkers> crowdWorkers_;
  std::unique_ptr<engine::InstancedModelEffect> crowdEffect_;
  std::vector<glm::vec3> crowdPositions_;
  std::unique_ptr<engine::ClipBounds> clipBounds_;  // each clip's box, for culling the crowd
  CrowdCulling crowdCulling_;
  // What the last frame drew, for --stats: crowd members and props per pass.
  struct DrawCounts {
    size_t crowdShadow = 0, crowdMain = 0, propsShadow = 0, propsMain = 0;
    size_t crowdMainPerLod[engine::kLodLevels] = {};
  } drawCounts_;
  engine::FrameStats crowdUpdateTimes_;
  CharacterController controller_;
  MovementTuning tuning_;
  Locomotion locomotion_;
  LocomotionClips clips_;
  FollowCamera follow_;
  bool posing_ = false;  // --clip/--time: a fixed clip and a camera framing the model

  engine::Camera camera_;
  engine::SceneLights lights_;
  World world_;
  CollisionWorld collision_;   // built from the world's layout; the controller moves through it
  Collectibles collectibles_;  // the world's gems and the round's clock
  CollisionGround ground_{&collision_};
  engine::FootIk footIk_;  // run inside the hero's update (its PoseSolver) once bound
  PathTrace trace_;
  engine::InputRecorder recorder_;
  engine::ContentManager content_;            // the game's content, registered as a service
  int heroPalette_ = 0, snappedPalette_ = 0;  // this frame's staged palettes' first bones
  double lastStepEnd_ = 0.0;  // game time at the end of the last update, where a record ends
  std::unique_ptr<engine::StaticModelEffect> staticEffect_;
  std::unique_ptr<engine::AnimatedModelEffect> animatedEffect_;
  std::unique_ptr<engine::GpuModel> gpuModel_;
  std::unique_ptr<engine::SkyGradient> sky_;
  std::unique_ptr<engine::BlobShadow> shadow_;
  std::unique_ptr<engine::ShadowMap> shadowMap_;
  std::unique_ptr<engine::DebugDraw> lines_;
  std::unique_ptr<engine::TextOverlay> text_;
#ifdef WALKER_HAS_IMGUI
  std::unique_ptr<ImGuiLayer> panel_;  // windowed runs only: headless frames stay reproducible
#endif
  std::vector<glm::mat4> bindPosePalette_;

  TeachingView teaching_;
  DebugView debugView_ = DebugView::kNone;
  int debugBone_ = 0;
  int browsedClip_ = -1;  // the clip browser's clip (C cycles), or -1 for gameplay
  float browseSpeed_ = 1.0f;
  bool showHelp_ = false;
  bool paused_ = false;
  bool gamepadActionHeld_ = false;
  bool screenshotRequested_ = false;
  int screenshotCount_ = 0;
  int framesSinceTitle_ = 0;
  char titleBuffer_[256] = {};
  char textBuffer_[1024] = {};
  char gemText_[96] = {};
};

}  // namespace walker
