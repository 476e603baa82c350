#include "game/collectibles.h"

#include <algorithm>

namespace walker {

void Collectibles::Reset(const std::vector<glm::vec3>& positions) {
  positions_ = positions;
  taken_.assign(positions_.size(), 0);
  Restart();
}

void Collectibles::Restart() {
  std::fill(taken_.begin(), taken_.end(), 0);
  collected_ = 0;
  elapsed_ = 0.0f;
}

void Collectibles::Update(const glm::vec3& feet, const Capsule& capsule, float dt) {
  if (Finished()) return;
  elapsed_ += dt;
  const float reach = kPickupReach;
  for (size_t i = 0; i < positions_.size(); ++i) {
    if (taken_[i]) continue;
    const glm::vec3& gem = positions_[i];
    const float y = std::clamp(gem.y, feet.y, feet.y + capsule.height);
    const glm::vec3 gap = gem - glm::vec3(feet.x, y, feet.z);
    if (glm::dot(gap, gap) > reach * reach) continue;
    taken_[i] = 1;
    ++collected_;
  }
}

}  // namespace walker
