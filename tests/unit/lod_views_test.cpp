// The models behind the level-of-detail close-ups, on the hero: each level holds exactly the
// triangles the runtime draws at that level, and the region model holds every triangle once, each
// part one dominant bone in that bone's colour.

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "engine/content/model_reader.h"
#include "engine/graphics/mesh_lod.h"
#include "tools/inspect/lod_views.h"

namespace {

engine::ModelData Hero() {
  return engine::ReadModelFile(WALKER_CONTENT_DIR "/hero.model");
}

TEST(LodViews, EachLevelHoldsThePartsIndicesAtThatLevel) {
  const engine::ModelData hero = Hero();
  size_t previous = hero.indices.size() + 1;
  for (int level = 0; level < engine::kLodLevels; ++level) {
    SCOPED_TRACE(level);
    const engine::ModelData lod = inspect::ModelAtLod(hero, level);
    ASSERT_EQ(lod.parts.size(), hero.parts.size());
    EXPECT_EQ(lod.vertices.size(), hero.vertices.size());
    for (size_t p = 0; p < hero.parts.size(); ++p) {
      const engine::MeshPart& part = lod.parts[p];
      EXPECT_EQ(part.firstVertex, hero.parts[p].firstVertex);
      EXPECT_EQ(part.material, hero.parts[p].material);
      const std::vector<uint32_t> expected = engine::PartAtLod(hero, hero.parts[p], level);
      ASSERT_EQ(part.indexCount, expected.size());
      EXPECT_TRUE(
          std::equal(expected.begin(), expected.end(), lod.indices.begin() + part.firstIndex));
    }
    EXPECT_LT(lod.indices.size(), previous) << "a level that is not coarser than the one before";
    previous = lod.indices.size();
  }
  EXPECT_EQ(inspect::ModelAtLod(hero, 0).indices, hero.indices);
}

TEST(LodViews, RegionModelSplitsPartsByDominantBone) {
  const engine::ModelData hero = inspect::ModelAtLod(Hero(), 1);
  const engine::ModelData regions = inspect::RegionModel(hero);
  EXPECT_EQ(regions.indices.size(), hero.indices.size());
  EXPECT_GT(regions.parts.size(), hero.parts.size());
  EXPECT_TRUE(regions.textures.empty());
  for (const engine::MeshPart& part : regions.parts) {
    const std::vector<int> bones = engine::TriangleRegions(regions, part);
    ASSERT_FALSE(bones.empty());
    EXPECT_TRUE(std::all_of(bones.begin(), bones.end(), [&](int b) { return b == bones[0]; }));
    const engine::MaterialData& material = regions.materials.at(part.material);
    EXPECT_EQ(glm::vec3(material.diffuseColor), inspect::RegionColor(bones[0]));
    EXPECT_EQ(material.texture, -1);
  }
  // Neighbouring bones get colours apart.
  for (int bone = 0; bone < 30; ++bone) {
    const glm::vec3 step = inspect::RegionColor(bone) - inspect::RegionColor(bone + 1);
    EXPECT_GT(std::abs(step.r) + std::abs(step.g) + std::abs(step.b), 0.2f) << bone;
  }
}

TEST(LodViews, APartOutsideTheModelIsAnError) {
  engine::ModelData hero = Hero();
  hero.parts[0].vertexCount = static_cast<uint32_t>(hero.vertices.size()) + 1;
  EXPECT_THROW(inspect::ModelAtLod(hero, 1), std::runtime_error);
  EXPECT_THROW(inspect::RegionModel(hero), std::runtime_error);
}

}  // namespace
