#pragma once
// SceneRenderer: the 3D part of a frame, the key light's shadow pass and then the main pass.
//
// The shadow pass draws the props and the characters into the shadow map, depth only, from the
// key light's camera centred on the hero. The main pass draws the props, the gems, the ground (with
// that shadow), the blob shadows (the props', the hero's under its pelvis, the crowd's), the
// characters (the hero, the crowd, the teaching view's twin) and the sky last. Each character's
// palette goes up once per frame and both passes only pick its base. The wireframe, bind-pose and
// weight views change how the characters are drawn here; the other views are drawn over the scene
// by DebugOverlay. Layout: the scene's lights, the effects, the hero's GPU model (with the crowd's
// coarser levels), the sky, the blob shadow, the shadow map and the bind pose's identity palette,
// made at Load(); pointers to the parts it draws, bound there; and the last frame's prop counts.
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "engine/graphics/animated_model_effect.h"
#include "engine/graphics/blob_shadow.h"
#include "engine/graphics/camera.h"
#include "engine/graphics/gpu_model.h"
#include "engine/graphics/graphics_device.h"
#include "engine/graphics/scene_lights.h"
#include "engine/graphics/shadow_map.h"
#include "engine/graphics/sky_gradient.h"
#include "engine/graphics/static_model_effect.h"
#include "game/character_controller.h"
#include "game/character_rig.h"
#include "game/collectibles.h"
#include "game/collision_world.h"
#include "game/debug_view.h"
#include "game/game_crowd.h"
#include "game/teaching_view.h"
#include "game/world.h"

namespace walker {

// What a frame shows besides the scene's state: the debug view, the heatmap's bone, whether the
// gems are out (not while posing) and the game time that turns them.
struct SceneView {
  DebugView view = DebugView::kNone;
  int debugBone = 0;
  bool gems = true;
  float time = 0.0f;
};

class SceneRenderer {
 public:
  SceneRenderer();  // the lights

  // Makes the GL objects and binds the parts drawn each frame, which must outlive the renderer's
  // draws. The hero's coarser levels are built only for a crowd, the one thing that draws them.
  void Load(const CharacterRig& rig, const CharacterController& hero, const TeachingView& teaching,
            GameCrowd& crowd, const World& world, const CollisionWorld& collision,
            const Collectibles& gems, bool crowdLevelsOfDetail);
  void Unload();

  // The cool light circles the hero once every 14 seconds of game time.
  void MoveLights(double gameTime);
  // Both passes into `device`'s frame, seen through `camera`.
  void Draw(engine::GraphicsDevice& device, const engine::Camera& camera, const SceneView& view);

  const engine::GpuModel* Model() const { return gpuModel_.get(); }
  size_t PropsDrawnInShadow() const { return propsShadow_; }
  size_t PropsDrawnInView() const { return propsMain_; }

 private:
  engine::Camera LightCamera() const;  // the key light's view, centred on the hero
  void StagePalettes(const SceneView& view);
  void ShadowPass(const engine::Camera& light, const SceneView& view);
  void MainPass(const engine::Camera& camera, const glm::mat4& lightViewProjection,
                const SceneView& view);
  void DrawBlobShadows(const glm::mat4& viewProjection);
  // The hero, the crowd members the pass draws, and the teaching twin.
  void DrawCharacters(const engine::Camera& camera, const SceneView& view, bool shadowPass);
  // One character with the staged palette that starts at `paletteBase`.
  void DrawCharacter(int paletteBase, const glm::mat4& world, const engine::Camera& camera,
                     const SceneView& view);

  engine::SceneLights lights_;
  std::unique_ptr<engine::StaticModelEffect> staticEffect_;
  std::unique_ptr<engine::StaticModelEffect> depthStaticEffect_;  // the shadow pass's props
  std::unique_ptr<engine::AnimatedModelEffect> animatedEffect_;
  std::unique_ptr<engine::GpuModel> gpuModel_;
  std::unique_ptr<engine::SkyGradient> sky_;
  std::unique_ptr<engine::BlobShadow> blobShadow_;
  std::unique_ptr<engine::ShadowMap> shadowMap_;
  std::vector<glm::mat4> bindPosePalette_;
  int heroPalette_ = 0, snappedPalette_ = 0;  // this frame's staged palettes' first bones

  const CharacterRig* rig_ = nullptr;
  const CharacterController* hero_ = nullptr;
  const TeachingView* teaching_ = nullptr;
  GameCrowd* crowd_ = nullptr;
  const World* world_ = nullptr;
  const CollisionWorld* collision_ = nullptr;
  const Collectibles* gems_ = nullptr;
  size_t propsShadow_ = 0, propsMain_ = 0;  // for --stats
};

}  // namespace walker
