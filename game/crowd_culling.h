#pragma once
// CrowdCulling: which crowd members each pass of a frame draws, and one upload that serves both.
//
// Every frame each member's box (its clip's ClipBounds box moved by its world matrix) is tested
// against the shadow map's light frustum and the player's view frustum. The members that pass
// either test are copied, palette and world matrix, into staging arrays ordered light-only first,
// then those in both, then view-only; so the instanced effect uploads them once, the shadow pass
// draws the range [0, ShadowCount()) and the main pass [ViewFirst(), ViewFirst() + ViewCount()).
// The staging arrays are sized for the whole crowd when it is bound, so a frame never allocates.
// With culling off, the crowd's own arrays are used as they are and both passes draw everyone.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "engine/animation/clip_bounds.h"
#include "engine/animation/crowd.h"
#include "engine/graphics/frustum.h"

namespace walker {

class CrowdCulling {
 public:
  // Sizes the staging for `crowd` (set-up time; allocates).
  void Bind(const engine::Crowd& crowd);

  void Partition(const engine::Crowd& crowd, const engine::ClipBounds& bounds,
                 const engine::Frustum& light, const engine::Frustum& view, bool enabled);

  const glm::mat4* Palettes() const { return palettes_; }
  const glm::mat4* Worlds() const { return worlds_; }
  size_t Count() const { return count_; }
  size_t ShadowCount() const { return shadowCount_; }
  size_t ViewFirst() const { return viewFirst_; }
  size_t ViewCount() const { return count_ - viewFirst_; }
  // Whether crowd member `instance` is in the player's view this frame (its blob shadow shows).
  bool InView(size_t instance) const { return (classes_[instance] & kInView) != 0; }

 private:
  static constexpr uint8_t kInLight = 1, kInView = 2;
  std::vector<uint8_t> classes_;
  std::vector<glm::mat4> stagedPalettes_, stagedWorlds_;
  const glm::mat4* palettes_ = nullptr;
  const glm::mat4* worlds_ = nullptr;
  size_t count_ = 0, shadowCount_ = 0, viewFirst_ = 0;
};

}  // namespace walker
