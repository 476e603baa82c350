#pragma once
// CrowdCulling: which crowd members each pass of a frame draws, at which level of detail, and one
// upload that serves both passes.
//
// Every frame each member's box (its clip's ClipBounds box moved by its world matrix) is tested
// against the shadow map's light frustum and the player's view frustum, and its level of detail is
// picked from the box's projected height on screen (kLodMinPixels). The members that pass either
// test are copied, palette and world matrix, into staging arrays grouped by level; within a level,
// light-only members come first, then those in both passes, then view-only ones. So the instanced
// effect uploads them once, and each pass draws one contiguous range per level: the shadow pass
// [ShadowFirst(l), +ShadowCount(l)) and the main pass [ViewFirst(l), +ViewCount(l)). The staging
// arrays are sized for the whole crowd when it is bound, so a frame never allocates. With culling
// and levels of detail both off, the crowd's own arrays are used as they are.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "engine/animation/affine_transform.h"
#include "engine/animation/clip_bounds.h"
#include "engine/animation/crowd.h"
#include "engine/graphics/frustum.h"
#include "engine/graphics/mesh_lod.h"

namespace walker {

// A member whose box is at least kLodMinPixels[l] pixels tall on screen is drawn at level l (the
// first level that fits): near characters keep the full mesh.
constexpr float kLodMinPixels[engine::kLodLevels] = {110.0f, 45.0f, 0.0f};
// The finest level a member casts its shadow-map shadow with. The map spends about 46 texels on a
// metre, so level 1 keeps a near member's shadow's outline while its vertex work, repeated for the
// shadow pass, drops to level 1's.
constexpr int kShadowCasterMinLod = 1;

// Where the player's camera is and how many pixels one unit at distance one spans vertically.
struct LodView {
  glm::vec3 eye{0.0f};
  float focalPixels = 0.0f;  // viewport height / (2 tan(fovY / 2))
};

class CrowdCulling {
 public:
  // Sizes the staging for `crowd` (set-up time; allocates).
  void Bind(const engine::Crowd& crowd);

  void Partition(const engine::Crowd& crowd, const engine::ClipBounds& bounds,
                 const engine::Frustum& light, const engine::Frustum& view, const LodView& lodView,
                 bool culling, bool levelsOfDetail);

  const engine::AffineTransform* Palettes() const { return palettes_; }
  const glm::mat4* Worlds() const { return worlds_; }
  size_t Count() const { return count_; }
  size_t ShadowFirst(int lod) const { return levels_[lod].first; }
  size_t ShadowCount(int lod) const { return levels_[lod].lightOnly + levels_[lod].both; }
  size_t ViewFirst(int lod) const { return levels_[lod].first + levels_[lod].lightOnly; }
  size_t ViewCount(int lod) const { return levels_[lod].both + levels_[lod].viewOnly; }
  size_t ShadowTotal() const;
  size_t ViewTotal() const;
  // Whether crowd member `instance` is in the player's view this frame (its blob shadow shows).
  bool InView(size_t instance) const { return (classes_[instance] & kInView) != 0; }

 private:
  static constexpr uint8_t kInLight = 1, kInView = 2;
  struct Level {
    size_t first = 0, lightOnly = 0, both = 0, viewOnly = 0;
  };
  std::vector<uint8_t> classes_, lods_;
  std::vector<engine::AffineTransform> stagedPalettes_;
  std::vector<glm::mat4> stagedWorlds_;
  const engine::AffineTransform* palettes_ = nullptr;
  const glm::mat4* worlds_ = nullptr;
  size_t count_ = 0;
  Level levels_[engine::kLodLevels];
};

}  // namespace walker
