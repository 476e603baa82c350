// OptimizePartOrder on a hand-made model: the renumbering stays inside the part, puts the vertices
// in first-use order with the unused ones after them, and moves whole vertices, so every triangle
// names the same vertices as before; kSource changes only the triangle order.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

#include "engine/content/model_data.h"
#include "tools/pipeline/mesh_order.h"

namespace {

engine::SkinnedVertex Vertex(float x, float y) {
  engine::SkinnedVertex v;
  v.position = glm::vec3(x, y, 0.0f);
  v.uv = glm::vec2(x * 0.1f, y * 0.1f);
  v.joints[0] = uint16_t(x);
  return v;
}

// Part 0: one triangle over vertices 0-2. Part 1: vertices 3-10 (local 0-7), a fan that starts at
// local vertex 6 and never uses local vertex 2.
engine::ModelData MakeModel() {
  engine::ModelData m;
  for (int i = 0; i < 11; ++i) m.vertices.push_back(Vertex(float(i), float(i % 3)));
  m.indices = {0, 1, 2};
  const std::vector<uint32_t> fan = {6, 0, 1, 6, 1, 3, 6, 3, 4, 6, 4, 5, 6, 5, 7};
  m.indices.insert(m.indices.end(), fan.begin(), fan.end());
  m.parts = {{0, 3, 0, 3, 0}, {3, uint32_t(fan.size()), 3, 8, 0}};
  return m;
}

bool Same(const engine::SkinnedVertex& a, const engine::SkinnedVertex& b) {
  return a.position == b.position && a.uv == b.uv && a.joints[0] == b.joints[0];
}

// Each triangle as its three vertices' x, rotated to start at the smallest (winding kept).
std::vector<std::array<float, 3>> Triangles(const engine::ModelData& m, const engine::MeshPart& p) {
  std::vector<std::array<float, 3>> triangles;
  for (uint32_t i = 0; i < p.indexCount; i += 3) {
    std::array<float, 3> t;
    for (int k = 0; k < 3; ++k)
      t[size_t(k)] =
          m.vertices[p.firstVertex + m.indices[p.firstIndex + i + uint32_t(k)]].position.x;
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    triangles.push_back(t);
  }
  std::sort(triangles.begin(), triangles.end());
  return triangles;
}

TEST(MeshOrder, VerticesFollowFirstUseWithinTheirPart) {
  const engine::ModelData before = MakeModel();
  engine::ModelData model = MakeModel();
  for (const engine::MeshPart& part : model.parts)
    pipeline::OptimizePartOrder(model, part, pipeline::VertexOrder::kFetch);
  ASSERT_EQ(model.vertices.size(), before.vertices.size());
  ASSERT_EQ(model.indices.size(), before.indices.size());

  for (size_t p = 0; p < model.parts.size(); ++p) {
    const engine::MeshPart& part = model.parts[p];
    EXPECT_EQ(Triangles(model, part), Triangles(before, before.parts[p])) << "part " << p;
    uint32_t used = 0;
    for (uint32_t i = 0; i < part.indexCount; ++i) {
      const uint32_t index = model.indices[part.firstIndex + i];
      ASSERT_LE(index, used) << "part " << p << " index " << i;
      if (index == used) ++used;
    }
    EXPECT_EQ(used, p == 0 ? 3u : 7u);
  }
  // The fan's first vertex (local 6) comes first; the unused local vertex 2 goes last.
  EXPECT_TRUE(Same(model.vertices[3], before.vertices[3 + 6]));
  EXPECT_TRUE(Same(model.vertices[10], before.vertices[3 + 2]));
  // Every vertex is still there once.
  for (const engine::SkinnedVertex& v : before.vertices) {
    EXPECT_EQ(std::count_if(model.vertices.begin(), model.vertices.end(),
                            [&](const engine::SkinnedVertex& w) { return Same(v, w); }),
              1);
  }
}

TEST(MeshOrder, SourceOrderKeepsTheVertices) {
  const engine::ModelData before = MakeModel();
  engine::ModelData model = MakeModel();
  for (const engine::MeshPart& part : model.parts)
    pipeline::OptimizePartOrder(model, part, pipeline::VertexOrder::kSource);
  for (size_t v = 0; v < model.vertices.size(); ++v)
    EXPECT_TRUE(Same(model.vertices[v], before.vertices[v])) << v;
  for (size_t p = 0; p < model.parts.size(); ++p)
    EXPECT_EQ(Triangles(model, model.parts[p]), Triangles(before, before.parts[p]));
}

}  // namespace
