#pragma once
// GameCrowd: the --crowd N characters of the demo, standing in rows behind the start.
//
// Each member shares the hero's model and plays its own gait clip at its own phase and speed. The
// engine's Crowd poses them all on two worker threads each update (timed, for --stats); each frame
// CrowdCulling sorts the members the light and the player see into one upload, by level of detail,
// and the instanced effect draws each pass's ranges of it. Layout: the Crowd and its workers, the
// members' ground positions (for their blob shadows), each clip's box, the culling's staging and
// the instanced effect; all sized at Load(), so Update() and the draws never allocate.
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "engine/animation/clip_bounds.h"
#include "engine/animation/crowd.h"
#include "engine/animation/crowd_workers.h"
#include "engine/core/frame_stats.h"
#include "engine/graphics/blob_shadow.h"
#include "engine/graphics/camera.h"
#include "engine/graphics/gpu_model.h"
#include "engine/graphics/instanced_model_effect.h"
#include "engine/graphics/scene_lights.h"
#include "game/character_rig.h"
#include "game/crowd_culling.h"

namespace walker {

class GameCrowd {
 public:
  // `count` members of `rig`'s model on its gait clips (any clips when it has none); none when
  // `count` is 0. `culling` and `levelsOfDetail` are --no-cull's and --no-lod's switches, inverted.
  void Load(const CharacterRig& rig, int count, bool culling, bool levelsOfDetail);
  // The GL side, the instanced effect: made with the scene's other GL objects
  // (SceneRenderer::Load).
  void LoadGraphics();
  void Unload();

  bool Empty() const { return crowd_ == nullptr; }
  void Update(float dt);
  // Which members the light's and the player's frusta hold, at which level, uploaded once.
  void Partition(const glm::mat4& lightViewProjection, const engine::Camera& camera,
                 float viewportHeight);
  // This frame's members for the shadow pass (`shadowPass`) or the main pass.
  void Draw(const engine::GpuModel& model, const engine::Camera& camera,
            const engine::SceneLights& lights, bool shadowPass);
  // A blob shadow `footprint` metres wide under each member in the player's view.
  void DrawShadows(engine::BlobShadow& shadow, const glm::mat4& viewProjection,
                   float footprint) const;

  // For --stats: what the last frame drew, and the update's cost.
  size_t Count() const { return crowd_ ? crowd_->Count() : 0; }
  int ThreadCount() const { return workers_ ? workers_->ThreadCount() : 0; }
  const engine::FrameStats& UpdateTimes() const { return updateTimes_; }
  size_t DrawnInShadow() const { return crowd_ ? culling_.ShadowTotal() : 0; }
  size_t DrawnInView() const { return crowd_ ? culling_.ViewTotal() : 0; }
  size_t DrawnInView(int lod) const { return crowd_ ? culling_.ViewCount(lod) : 0; }

 private:
  std::unique_ptr<engine::Crowd> crowd_;
  std::unique_ptr<engine::CrowdWorkers> workers_;
  std::unique_ptr<engine::InstancedModelEffect> effect_;
  std::unique_ptr<engine::ClipBounds> clipBounds_;  // each clip's box, for culling
  std::vector<glm::vec3> positions_;
  CrowdCulling culling_;
  engine::FrameStats updateTimes_;
  bool cullingOn_ = true, levelsOfDetail_ = true;
};

}  // namespace walker
