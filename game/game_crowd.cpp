#include "game/game_crowd.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "engine/graphics/frustum.h"

namespace walker {

void GameCrowd::Load(const CharacterRig& rig, int count, bool culling, bool levelsOfDetail) {
  cullingOn_ = culling;
  levelsOfDetail_ = levelsOfDetail;
  if (count <= 0) return;
  // Rows of ten behind the start, each member with its own clip, phase and speed.
  crowd_ = std::make_unique<engine::Crowd>(rig.Model().data, count);
  workers_ = std::make_unique<engine::CrowdWorkers>(2);
  const LocomotionClips& clips = rig.Clips();
  const int gaits[3] = {clips.idle, clips.walk, clips.run};
  for (int i = 0; i < count; ++i) {
    int clip = gaits[i % 3];
    if (clip < 0) clip = crowd_->ClipCount() > 0 ? i % crowd_->ClipCount() : -1;
    const glm::vec3 position((i % 10 - 4.5f) * 1.4f, 0.0f, -4.0f - (i / 10) * 1.8f);
    crowd_->Add(clip, 0.37f * i, 0.8f + 0.05f * (i % 9), rig.World(position, 0.0f));
    positions_.push_back(position);
  }
  clipBounds_ = std::make_unique<engine::ClipBounds>(rig.Model().data);
  culling_.Bind(*crowd_);
}

void GameCrowd::LoadGraphics() {
  if (crowd_) effect_ = std::make_unique<engine::InstancedModelEffect>();
}

void GameCrowd::Unload() {
  effect_.reset();
}

void GameCrowd::Update(float dt) {
  if (!crowd_) return;
  const auto start = std::chrono::steady_clock::now();
  crowd_->Update(dt, workers_.get());
  updateTimes_.Record(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
}

void GameCrowd::Partition(const glm::mat4& lightViewProjection, const engine::Camera& camera,
                          float viewportHeight) {
  if (!crowd_) return;
  const LodView lodView{camera.position, viewportHeight / (2.0f * std::tan(0.5f * camera.fovY))};
  culling_.Partition(*crowd_, *clipBounds_, engine::Frustum(lightViewProjection),
                     engine::Frustum(camera.Projection() * camera.View()), lodView, cullingOn_,
                     levelsOfDetail_);
  effect_->SetInstances(engine::RowsOf(culling_.Palettes()), crowd_->BoneCount(), culling_.Worlds(),
                        culling_.Count());
}

void GameCrowd::Draw(const engine::GpuModel& model, const engine::Camera& camera,
                     const engine::SceneLights& lights, bool shadowPass) {
  if (!crowd_ || culling_.Count() == 0) return;
  // One instanced draw per part and level for the pass's ranges; the palettes went up once.
  effect_->SetView(camera.View());
  effect_->SetProjection(camera.Projection());
  effect_->Apply();
  effect_->SetLights(lights, camera.position);
  for (int lod = 0; lod < engine::kLodLevels; ++lod) {
    const size_t first = shadowPass ? culling_.ShadowFirst(lod) : culling_.ViewFirst(lod);
    const size_t count = shadowPass ? culling_.ShadowCount(lod) : culling_.ViewCount(lod);
    if (count == 0) continue;
    // Closed parts show only their front faces, from the light as from the eye, so both passes
    // cull their back faces; open parts stay two-sided.
    if (shadowPass) {
      effect_->DrawDepth(model, first, count, std::max(lod, kShadowCasterMinLod), true);
    } else {
      effect_->Draw(model, first, count, lod, true);
    }
  }
}

void GameCrowd::DrawShadows(engine::BlobShadow& shadow, const glm::mat4& viewProjection,
                            float footprint) const {
  for (size_t i = 0; i < positions_.size(); ++i) {
    if (!culling_.InView(i)) continue;
    shadow.Draw(viewProjection, positions_[i], glm::vec2(footprint), 0.5f);
  }
}

}  // namespace walker
