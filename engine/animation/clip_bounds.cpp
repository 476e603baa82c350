#include "engine/animation/clip_bounds.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/animation/affine_transform.h"
#include "engine/animation/crowd.h"

namespace engine {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

Box EmptyBox() {
  return {glm::vec3(kInfinity), glm::vec3(-kInfinity)};
}

bool IsEmpty(const Box& box) {
  return box.min.x > box.max.x;
}

// The union of every influencing bone's vertex box moved by that bone's palette matrix.
Box PosedBox(const std::vector<Box>& boneBoxes, const AffineTransform* palette) {
  Box posed = EmptyBox();
  for (size_t bone = 0; bone < boneBoxes.size(); ++bone) {
    if (IsEmpty(boneBoxes[bone])) continue;
    posed = Union(posed, TransformBox(ToMat4(palette[bone]), boneBoxes[bone]));
  }
  return posed;
}

}  // namespace

ClipBounds::ClipBounds(const std::shared_ptr<const ModelData>& model, float samplesPerSecond,
                       float marginFraction) {
  const size_t boneCount = model->skeleton.BoneCount();
  std::vector<Box> boneBoxes(boneCount, EmptyBox());
  Box rigid = EmptyBox();  // vertices no valid bone moves stay where they are
  for (const SkinnedVertex& vertex : model->vertices) {
    bool moved = false;
    for (int i = 0; i < 4; ++i) {
      if (!(vertex.weights[i] > 0.0f) || vertex.joints[i] >= boneCount) continue;
      Box& box = boneBoxes[vertex.joints[i]];
      box.min = glm::min(box.min, vertex.position);
      box.max = glm::max(box.max, vertex.position);
      moved = true;
    }
    if (!moved) rigid = Union(rigid, Box{vertex.position, vertex.position});
  }

  bindPose_ = {model->boundsMin, model->boundsMax};
  const float margin = marginFraction * glm::length(bindPose_.max - bindPose_.min);
  auto finish = [&](Box box) {
    if (!IsEmpty(rigid)) box = Union(box, rigid);
    if (IsEmpty(box)) box = bindPose_;
    return Box{box.min - glm::vec3(margin), box.max + glm::vec3(margin)};
  };

  // One crowd instance poses each sample through the runtime's own pose pipeline.
  Crowd crowd(model, 1);
  crowd.Add(-1, 0.0f, 1.0f, glm::mat4(1.0f), false);
  const int clipCount = crowd.ClipCount();
  clips_.reserve(clipCount);
  for (int clip = 0; clip < clipCount; ++clip) {
    const float duration = model->skeleton.Animations()[clip].duration;
    const int samples = std::max(1, static_cast<int>(std::ceil(duration * samplesPerSecond)));
    Box box = EmptyBox();
    for (int s = 0; s <= samples; ++s) {
      // The last sample is just before the end: a looping clip wraps exactly at its duration.
      const float time = std::min(duration * s / samples, std::nextafter(duration, 0.0f));
      crowd.Play(0, clip, std::max(time, 0.0f), false);
      crowd.Update(0.0f);
      box = Union(box, PosedBox(boneBoxes, crowd.Palette(0)));
    }
    clips_.push_back(finish(box));
  }
  bindPose_ = {bindPose_.min - glm::vec3(margin), bindPose_.max + glm::vec3(margin)};
  all_ = bindPose_;
  for (const Box& box : clips_) all_ = Union(all_, box);
}

}  // namespace engine
