#include "game/crowd_culling.h"

#include <algorithm>

namespace walker {

void CrowdCulling::Bind(const engine::Crowd& crowd) {
  classes_.assign(crowd.Count(), kInLight | kInView);
  lods_.assign(crowd.Count(), 0);
  stagedPalettes_.resize(crowd.Count() * crowd.BoneCount());
  stagedWorlds_.resize(crowd.Count());
}

size_t CrowdCulling::ShadowTotal() const {
  size_t total = 0;
  for (int lod = 0; lod < engine::kLodLevels; ++lod) total += ShadowCount(lod);
  return total;
}

size_t CrowdCulling::ViewTotal() const {
  size_t total = 0;
  for (int lod = 0; lod < engine::kLodLevels; ++lod) total += ViewCount(lod);
  return total;
}

void CrowdCulling::Partition(const engine::Crowd& crowd, const engine::ClipBounds& bounds,
                             const engine::Frustum& light, const engine::Frustum& view,
                             const LodView& lodView, bool culling, bool levelsOfDetail) {
  const size_t members = std::min(crowd.Count(), classes_.size());
  for (Level& level : levels_) level = Level{};
  if (!culling && !levelsOfDetail) {
    std::fill(classes_.begin(), classes_.end(), kInLight | kInView);
    palettes_ = crowd.Palettes();
    worlds_ = crowd.Worlds();
    count_ = members;
    levels_[0].both = members;
    return;
  }
  for (size_t i = 0; i < members; ++i) {
    const engine::Box box =
        engine::TransformBox(crowd.World(i), bounds.ForClip(crowd.Instance(i).clip.clip));
    uint8_t found = kInLight | kInView;
    if (culling) {
      found = (light.Intersects(box) ? kInLight : 0) | (view.Intersects(box) ? kInView : 0);
    }
    classes_[i] = found;
    int lod = 0;
    if (levelsOfDetail) {
      const glm::vec3 center = 0.5f * (box.min + box.max);
      const float distance = std::max(glm::length(center - lodView.eye), 1e-3f);
      const float pixels = (box.max.y - box.min.y) * lodView.focalPixels / distance;
      while (lod + 1 < engine::kLodLevels && pixels < kLodMinPixels[lod]) ++lod;
    }
    lods_[i] = static_cast<uint8_t>(lod);
    Level& level = levels_[lod];
    level.lightOnly += found == kInLight;
    level.both += found == (kInLight | kInView);
    level.viewOnly += found == kInView;
  }
  // Each level's block: light-only members, then those both passes draw, then view-only ones.
  size_t next[engine::kLodLevels][4];
  size_t start = 0;
  for (int lod = 0; lod < engine::kLodLevels; ++lod) {
    Level& level = levels_[lod];
    level.first = start;
    next[lod][kInLight] = start;
    next[lod][kInLight | kInView] = start + level.lightOnly;
    next[lod][kInView] = start + level.lightOnly + level.both;
    start += level.lightOnly + level.both + level.viewOnly;
  }
  const size_t bones = crowd.BoneCount();
  for (size_t i = 0; i < members; ++i) {
    const uint8_t found = classes_[i];
    if (found == 0) continue;
    const size_t slot = next[lods_[i]][found]++;
    std::copy(crowd.Palette(i), crowd.Palette(i) + bones, stagedPalettes_.begin() + slot * bones);
    stagedWorlds_[slot] = crowd.World(i);
  }
  palettes_ = stagedPalettes_.data();
  worlds_ = stagedWorlds_.data();
  count_ = start;
}

}  // namespace walker
