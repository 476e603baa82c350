// ClipBounds and Frustum, the two halves of culling: a clip's box holds the skinned mesh at every
// moment of the clip (checked between the box's own samples, on real exported characters), and
// the frustum test never rejects a box that reaches into the view.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/animation/affine_transform.h"
#include "engine/animation/clip_bounds.h"
#include "engine/animation/cpu_skinning.h"
#include "engine/animation/crowd.h"
#include "engine/content/bounding_box.h"
#include "engine/graphics/frustum.h"

#if __has_include("tools/pipeline/pipeline.h")
#include <filesystem>

#include "tools/pipeline/pipeline.h"
#define WALKER_TEST_HAS_PIPELINE 1
#endif

namespace {

bool Contains(const engine::Box& box, const glm::vec3& p) {
  return p.x >= box.min.x && p.y >= box.min.y && p.z >= box.min.z && p.x <= box.max.x &&
         p.y <= box.max.y && p.z <= box.max.z;
}

#ifdef WALKER_TEST_HAS_PIPELINE
// The vertices outside their clip's box, over every clip posed at `timesPerSecond` moments per
// second, none of them on the box's own 30 Hz samples.
size_t VerticesOutside(const std::shared_ptr<const engine::ModelData>& model,
                       const engine::ClipBounds& bounds, float timesPerSecond) {
  engine::Crowd crowd(model, 1);
  crowd.Add(-1, 0.0f, 1.0f, glm::mat4(1.0f), false);
  std::vector<glm::vec3> skinned(model->vertices.size());
  std::vector<glm::mat4> palette(crowd.BoneCount());
  size_t outside = 0;
  for (int clip = 0; clip < crowd.ClipCount(); ++clip) {
    const float duration = model->skeleton.Animations()[clip].duration;
    for (float t = 0.0137f; t < duration; t += 1.0f / timesPerSecond) {
      crowd.Play(0, clip, t, false);
      crowd.Update(0.0f);
      for (size_t b = 0; b < palette.size(); ++b) palette[b] = engine::ToMat4(crowd.Palette(0)[b]);
      engine::SkinVertices(model->vertices.data(), model->vertices.size(), palette.data(),
                           palette.size(), skinned.data(), nullptr);
      for (const glm::vec3& p : skinned) outside += !Contains(bounds.ForClip(clip), p);
    }
  }
  return outside;
}

TEST(ClipBounds, EverySkinnedVertexOfEveryClipOfTheSharedAssetsIsInsideItsClipsBox) {
  int checked = 0;
  for (const char* name : {"robot.glb", "girl.glb", "greenman.glb", "rigged_figure.glb"}) {
    const std::filesystem::path path = std::filesystem::path(WALKER_SHARED_ASSETS) / name;
    if (!std::filesystem::exists(path)) continue;
    SCOPED_TRACE(name);
    auto model = std::make_shared<const engine::ModelData>(pipeline::CompileModel(path.string()));
    const engine::ClipBounds bounds(model);
    EXPECT_EQ(VerticesOutside(model, bounds, 97.0f), 0u);
    // The check has teeth: one sample per second and no margin lets the motion escape the box.
    const engine::ClipBounds coarse(model, 1.0f, 0.0f);
    if (std::string(name) == "robot.glb") {
      EXPECT_GT(VerticesOutside(model, coarse, 97.0f), 0u);
    }
    // Every clip's box holds the bind pose's box or moves away from it, never smaller than the
    // mesh: a box of a moving clip is at least as tall as a tenth of the model.
    for (int clip = 0; clip < static_cast<int>(model->skeleton.Animations().size()); ++clip) {
      const engine::Box& box = bounds.ForClip(clip);
      EXPECT_GT(box.max.y - box.min.y, 0.1f * (model->boundsMax.y - model->boundsMin.y));
      EXPECT_TRUE(Contains(bounds.AllClips(), box.min) && Contains(bounds.AllClips(), box.max));
    }
    ++checked;
  }
  if (checked == 0) {
    GTEST_SKIP() << "no shared assets in " << WALKER_SHARED_ASSETS
                 << " (the shared test assets are not part of the project)";
  }
}
#endif

TEST(Frustum, KeepsBoxesInViewAndRejectsBoxesBehindBesideAndBeyond) {
  const glm::mat4 view =
      glm::lookAt(glm::vec3(0.0f, 0.0f, 0.0f), glm::vec3(0.0f, 0.0f, -1.0f), glm::vec3(0, 1, 0));
  const glm::mat4 projection = glm::perspective(glm::radians(60.0f), 16.0f / 9.0f, 0.5f, 50.0f);
  const engine::Frustum frustum(projection * view);
  auto unitBoxAt = [](glm::vec3 c) { return engine::Box{c - 0.5f, c + 0.5f}; };
  EXPECT_TRUE(frustum.Intersects(unitBoxAt({0, 0, -10})));
  EXPECT_FALSE(frustum.Intersects(unitBoxAt({0, 0, 10})));    // behind
  EXPECT_FALSE(frustum.Intersects(unitBoxAt({40, 0, -10})));  // far to the right
  EXPECT_FALSE(frustum.Intersects(unitBoxAt({-40, 0, -10})));
  EXPECT_FALSE(frustum.Intersects(unitBoxAt({0, 30, -10})));  // above
  EXPECT_FALSE(frustum.Intersects(unitBoxAt({0, 0, -60})));   // beyond the far plane
  // A box straddling the near plane, and one around the whole view, are kept.
  EXPECT_TRUE(frustum.Intersects(unitBoxAt({0, 0, -0.4f})));
  EXPECT_TRUE(frustum.Intersects(engine::Box{glm::vec3(-100.0f), glm::vec3(100.0f)}));
}

TEST(Frustum, NeverRejectsABoxWithACornerInView) {
  const glm::mat4 viewProjection =
      glm::perspective(glm::radians(50.0f), 1.5f, 0.3f, 40.0f) *
      glm::lookAt(glm::vec3(3.0f, 2.0f, 5.0f), glm::vec3(0.0f), glm::vec3(0, 1, 0));
  const engine::Frustum frustum(viewProjection);
  std::mt19937 random(7);
  std::uniform_real_distribution<float> position(-30.0f, 30.0f), size(0.05f, 4.0f);
  int inView = 0, rejected = 0;
  for (int i = 0; i < 20000; ++i) {
    const glm::vec3 corner(position(random), position(random), position(random));
    const engine::Box box{corner, corner + glm::vec3(size(random), size(random), size(random))};
    bool cornerInView = false;
    for (int c = 0; c < 8; ++c) {
      const glm::vec3 p((c & 1) ? box.max.x : box.min.x, (c & 2) ? box.max.y : box.min.y,
                        (c & 4) ? box.max.z : box.min.z);
      const glm::vec4 clip = viewProjection * glm::vec4(p, 1.0f);
      cornerInView |=
          std::abs(clip.x) <= clip.w && std::abs(clip.y) <= clip.w && std::abs(clip.z) <= clip.w;
    }
    const bool kept = frustum.Intersects(box);
    if (cornerInView) {
      ++inView;
      EXPECT_TRUE(kept) << "box at " << corner.x << ", " << corner.y << ", " << corner.z;
    }
    rejected += !kept;
  }
  EXPECT_GT(inView, 100);
  EXPECT_GT(rejected, 10000);  // most random boxes are out of view, and are rejected
}

TEST(Box, TransformBoxHoldsEveryTransformedCorner) {
  const engine::Box box{glm::vec3(-1.0f, 0.0f, -0.5f), glm::vec3(2.0f, 3.0f, 0.5f)};
  const glm::mat4 matrix =
      glm::scale(glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(4.0f, 1.0f, -2.0f)), 0.7f,
                             glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f))),
                 glm::vec3(1.5f, 0.5f, 2.0f));
  const engine::Box moved = engine::TransformBox(matrix, box);
  glm::vec3 lowest(1e9f), highest(-1e9f);
  for (int c = 0; c < 8; ++c) {
    const glm::vec3 p((c & 1) ? box.max.x : box.min.x, (c & 2) ? box.max.y : box.min.y,
                      (c & 4) ? box.max.z : box.min.z);
    const glm::vec3 q(matrix * glm::vec4(p, 1.0f));
    lowest = glm::min(lowest, q);
    highest = glm::max(highest, q);
  }
  // The tightest axis-aligned box of the corners is exactly what TransformBox gives.
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(moved.min[axis], lowest[axis], 1e-4f);
    EXPECT_NEAR(moved.max[axis], highest[axis], 1e-4f);
  }
}

}  // namespace
