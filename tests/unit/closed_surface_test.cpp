// Closed surfaces (engine/graphics/closed_surface.h): a cube with a vertex per face corner, as UV
// seams split them, is closed; with a face gone, a face wound the wrong way, a face twice or a
// collapsed triangle it is not, nor is it turned inside out. The generated hero is closed at every
// level of detail.
#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "engine/content/model_reader.h"
#include "engine/graphics/closed_surface.h"
#include "engine/graphics/mesh_lod.h"
#include "engine/graphics/primitives.h"

namespace {

// A unit cube: 24 vertices (four per face, unshared) and 12 triangles wound counter-clockwise
// seen from outside. Each face is (corner, u axis, v axis) with u x v pointing out.
engine::ModelData Cube(std::vector<uint32_t>& indices) {
  engine::ModelData model;
  const glm::vec3 faces[6][3] = {
      {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}}, {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}}};
  for (const auto& face : faces) {
    const uint32_t base = static_cast<uint32_t>(model.vertices.size());
    for (const glm::vec2 c : {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(1, 1), glm::vec2(0, 1)}) {
      engine::SkinnedVertex v;
      v.position = face[0] + c.x * face[1] + c.y * face[2];
      model.vertices.push_back(v);
    }
    indices.insert(indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  return model;
}

TEST(ClosedSurface, ACubeWithSeamsIsClosedAndEveryFlawOpensIt) {
  std::vector<uint32_t> indices;
  const engine::ModelData cube = Cube(indices);
  EXPECT_EQ(engine::CountOpenEdges(cube, 0, indices.data(), indices.size()), 0u);
  EXPECT_TRUE(engine::IsClosedSurface(cube, 0, indices.data(), indices.size()));

  std::vector<uint32_t> missing(indices.begin(), indices.end() - 6);  // the last face gone
  EXPECT_EQ(engine::CountOpenEdges(cube, 0, missing.data(), missing.size()), 4u);
  EXPECT_FALSE(engine::IsClosedSurface(cube, 0, missing.data(), missing.size()));

  std::vector<uint32_t> flipped = indices;  // one triangle wound the other way
  std::swap(flipped[1], flipped[2]);
  EXPECT_FALSE(engine::IsClosedSurface(cube, 0, flipped.data(), flipped.size()));

  std::vector<uint32_t> twice = indices;  // a face drawn twice: three triangles on its edges
  twice.insert(twice.end(), indices.begin(), indices.begin() + 6);
  EXPECT_FALSE(engine::IsClosedSurface(cube, 0, twice.data(), twice.size()));

  std::vector<uint32_t> collapsed = indices;  // a sliver whose corners weld to one edge
  collapsed.insert(collapsed.end(), {0, 1, 1});
  EXPECT_FALSE(engine::IsClosedSurface(cube, 0, collapsed.data(), collapsed.size()));

  EXPECT_FALSE(engine::IsClosedSurface(cube, 0, indices.data(), 0));

  // Inside out: every triangle wound the other way is closed but faces in, and is refused; so is a
  // second cube inside out beside a right one (each shell must face out).
  std::vector<uint32_t> inverted = indices;
  for (size_t t = 0; t < inverted.size(); t += 3) std::swap(inverted[t + 1], inverted[t + 2]);
  EXPECT_EQ(engine::CountOpenEdges(cube, 0, inverted.data(), inverted.size()), 0u);
  EXPECT_FALSE(engine::IsClosedSurface(cube, 0, inverted.data(), inverted.size()));
  engine::ModelData pair = cube;
  for (engine::SkinnedVertex v : cube.vertices) {
    v.position += glm::vec3(3.0f, 0.0f, 0.0f);
    pair.vertices.push_back(v);
  }
  std::vector<uint32_t> both = indices;
  for (uint32_t index : indices) both.push_back(index + 24);
  EXPECT_TRUE(engine::IsClosedSurface(pair, 0, both.data(), both.size()));
  both.resize(indices.size());
  for (uint32_t index : inverted) both.push_back(index + 24);
  EXPECT_FALSE(engine::IsClosedSurface(pair, 0, both.data(), both.size()));
}

// The generated hero is a closed surface at every level GpuModel builds (herogen caps every tube),
// so the crowd's far levels cull its back faces.
TEST(ClosedSurface, TheHeroIsClosedAtEveryLevel) {
  const std::filesystem::path hero = std::filesystem::path(WALKER_CONTENT_DIR) / "hero.model";
  if (!std::filesystem::exists(hero)) GTEST_SKIP() << "no hero.model at " << hero;
  const engine::ModelData model = engine::ReadModelFile(hero.string());
  for (const engine::MeshPart& part : model.parts) {
    for (int level = 0; level < engine::kLodLevels; ++level) {
      const std::vector<uint32_t> indices = engine::PartAtLod(model, part, level);
      const size_t open =
          engine::CountOpenEdges(model, part.firstVertex, indices.data(), indices.size());
      EXPECT_EQ(open, 0u) << "level " << level << ", " << indices.size() / 3 << " triangles";
      EXPECT_TRUE(engine::IsClosedSurface(model, part.firstVertex, indices.data(), indices.size()))
          << "level " << level << " faces out";
    }
  }
}

// The world's props are boxes and spheres, whose shadow-map draws cull their back faces when
// their meshes are closed; the ground plane is open.
TEST(ClosedSurface, TheWorldsPrimitivesAreClosedAndTheGroundIsNot) {
  const auto closed = [](const engine::MeshGeometry& geometry) {
    return engine::IsClosedSurface(geometry.vertices.data(), geometry.indices.data(),
                                   geometry.indices.size());
  };
  EXPECT_TRUE(closed(engine::MakeBox(glm::vec3(0.0f), glm::vec3(1.0f))));
  EXPECT_TRUE(closed(engine::MakeSphere(glm::vec3(0.0f), 1.0f, 24, 14)));
  EXPECT_TRUE(closed(engine::MakeSphere(glm::vec3(1.0f), 0.5f, 8, 5)));
  EXPECT_FALSE(closed(engine::MakeGroundPlane(10.0f, 1)));
  EXPECT_FALSE(closed(engine::MakeGroundPlane(10.0f, 4)));
}

}  // namespace
