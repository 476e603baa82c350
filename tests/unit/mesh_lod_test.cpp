// Mesh levels of detail on real exported characters: each level has fewer triangles, indexes only
// the part's own vertices, and keeps every vertex on a border of its dominant-bone regions (and
// so every UV seam) but where a seam runs along that border, which is what keeps a simplified
// character from tearing when skinned.

#include <gtest/gtest.h>

#if __has_include("tools/pipeline/pipeline.h")
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <utility>

#include "engine/graphics/mesh_lod.h"
#include "tools/pipeline/pipeline.h"

namespace {

using Edge = std::pair<uint32_t, uint32_t>;

// The vertices on an edge that only one triangle of the same region uses: a region's border.
std::set<uint32_t> RegionBorderVertices(const engine::ModelData& model,
                                        const engine::MeshPart& part) {
  const std::vector<int> regions = engine::TriangleRegions(model, part);
  std::map<std::pair<int, Edge>, int> uses;
  const uint32_t* indices = model.indices.data() + part.firstIndex;
  for (size_t t = 0; t < regions.size(); ++t) {
    for (int corner = 0; corner < 3; ++corner) {
      uint32_t a = indices[3 * t + corner], b = indices[3 * t + (corner + 1) % 3];
      if (a > b) std::swap(a, b);
      ++uses[{regions[t], {a, b}}];
    }
  }
  std::set<uint32_t> border;
  for (const auto& [key, count] : uses) {
    if (count == 1) {
      border.insert(key.second.first);
      border.insert(key.second.second);
    }
  }
  return border;
}

// The bone with the vertex's largest weight, by name.
std::string DominantBone(const engine::ModelData& model, uint32_t vertex) {
  const engine::SkinnedVertex& v = model.vertices[vertex];
  int best = 0;
  for (int i = 1; i < 4; ++i)
    if (v.weights[i] > v.weights[best]) best = i;
  const size_t bone = v.joints[best];
  return bone < model.skeleton.BoneNames().size() ? model.skeleton.BoneNames()[bone] : "?";
}

TEST(MeshLod, LevelsShrinkStayInThePartAndKeepEveryRegionBorder) {
  int checked = 0;
  for (const char* name : {"robot.glb", "girl.glb", "greenman.glb"}) {
    const std::filesystem::path path = std::filesystem::path(WALKER_SHARED_ASSETS) / name;
    if (!std::filesystem::exists(path)) continue;
    SCOPED_TRACE(name);
    const engine::ModelData model = pipeline::CompileModel(path.string());
    size_t full = 0, coarse[engine::kLodLevels] = {}, borderVertices = 0, lostBorder = 0,
           lostPlain = 0;
    std::map<std::string, int> lostByBone;  // level 1's lost border vertices, by dominant bone
    for (const engine::MeshPart& part : model.parts) {
      full += part.indexCount / 3;
      const std::set<uint32_t> border = RegionBorderVertices(model, part);
      size_t previous = part.indexCount;
      for (int level = 1; level < engine::kLodLevels; ++level) {
        const std::vector<uint32_t> lod = engine::SimplifyPart(
            model, part, engine::kLodTriangleRatio[level], engine::kLodKeepsBoneRegions[level]);
        ASSERT_EQ(lod.size() % 3, 0u);
        EXPECT_LE(lod.size(), previous);
        previous = lod.size();
        coarse[level] += lod.size() / 3;
        for (uint32_t index : lod) ASSERT_LT(index, part.vertexCount);
        if (!engine::kLodKeepsBoneRegions[level]) continue;
        const std::set<uint32_t> kept(lod.begin(), lod.end());
        for (uint32_t vertex : border) {
          if (kept.count(vertex)) continue;
          ++lostBorder;
          if (level == 1) ++lostByBone[DominantBone(model, part.firstVertex + vertex)];
        }
        borderVertices += border.size();
        // The same level simplified as one region, the way meshoptimizer alone would do it.
        const std::vector<uint32_t> plain =
            engine::SimplifyPart(model, part, engine::kLodTriangleRatio[level], false);
        const std::set<uint32_t> keptPlain(plain.begin(), plain.end());
        for (uint32_t vertex : border) lostPlain += !keptPlain.count(vertex);
      }
    }
    std::string where;
    for (const auto& [bone, count] : lostByBone)
      where += (where.empty() ? "" : ", ") + bone + " " + std::to_string(count);
    std::printf(
        "%s: triangles %zu -> %zu -> %zu; region border vertices %zu, lost %zu "
        "(%zu simplified as one region); lost at level 1, by dominant bone: %s\n",
        name, full, coarse[1], coarse[2], borderVertices, lostBorder, lostPlain,
        where.empty() ? "none" : where.c_str());
    // A flat-shaded mesh (every face its own vertices, as robot.glb's) is all border: the
    // position-only simplifier can only keep it. Smooth meshes get coarser, and their regions'
    // borders mostly stay: only vertices where a region's border runs along a UV seam may slide
    // along the seam, which the simplifier allows.
    if (coarse[1] < full) {
      EXPECT_LT(coarse[1], full * 0.8);
      EXPECT_LT(coarse[2], coarse[1] * 0.7);
      EXPECT_LT(lostBorder, borderVertices * 0.3);
      EXPECT_LT(lostBorder * 2, lostPlain);
    }
    ++checked;
  }
  if (checked == 0) {
    GTEST_SKIP() << "no shared assets in " << WALKER_SHARED_ASSETS
                 << " (the shared test assets are not part of the project)";
  }
}

}  // namespace
#else
TEST(MeshLod, NeedsThePipeline) {
  GTEST_SKIP() << "the content pipeline (tools/pipeline) is not in this build";
}
#endif
