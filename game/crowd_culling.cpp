#include "game/crowd_culling.h"

#include <algorithm>

namespace walker {

void CrowdCulling::Bind(const engine::Crowd& crowd) {
  classes_.assign(crowd.Count(), kInLight | kInView);
  stagedPalettes_.resize(crowd.Count() * crowd.BoneCount());
  stagedWorlds_.resize(crowd.Count());
}

void CrowdCulling::Partition(const engine::Crowd& crowd, const engine::ClipBounds& bounds,
                             const engine::Frustum& light, const engine::Frustum& view,
                             bool enabled) {
  const size_t members = std::min(crowd.Count(), classes_.size());
  if (!enabled) {
    std::fill(classes_.begin(), classes_.end(), kInLight | kInView);
    palettes_ = crowd.Palettes();
    worlds_ = crowd.Worlds();
    count_ = shadowCount_ = members;
    viewFirst_ = 0;
    return;
  }
  size_t lightOnly = 0, both = 0, viewOnly = 0;
  for (size_t i = 0; i < members; ++i) {
    const engine::Box box =
        engine::TransformBox(crowd.World(i), bounds.ForClip(crowd.Instance(i).clip.clip));
    const uint8_t found =
        (light.Intersects(box) ? kInLight : 0) | (view.Intersects(box) ? kInView : 0);
    classes_[i] = found;
    lightOnly += found == kInLight;
    both += found == (kInLight | kInView);
    viewOnly += found == kInView;
  }
  // Light-only members first, then those both passes draw, then view-only ones.
  size_t next[4] = {0, 0, lightOnly + both, lightOnly};
  const size_t bones = crowd.BoneCount();
  for (size_t i = 0; i < members; ++i) {
    const uint8_t found = classes_[i];
    if (found == 0) continue;
    const size_t slot = next[found]++;
    std::copy(crowd.Palette(i), crowd.Palette(i) + bones, stagedPalettes_.begin() + slot * bones);
    stagedWorlds_[slot] = crowd.World(i);
  }
  palettes_ = stagedPalettes_.data();
  worlds_ = stagedWorlds_.data();
  count_ = lightOnly + both + viewOnly;
  shadowCount_ = lightOnly + both;
  viewFirst_ = lightOnly;
}

}  // namespace walker
