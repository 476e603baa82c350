// Skin variants: a vertex's influence count follows the shaders' rule (fourth weight recomputed
// as 1 - x - y - z), and a part gets the narrowest of the 1-, 2- and 4-bone variants that blends
// all of its vertices' non-zero weights. robot.glb, when the shared test assets are present, is
// mostly rigid parts.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "engine/graphics/skin_influences.h"
#if __has_include("tools/pipeline/pipeline.h")
#include "tools/pipeline/pipeline.h"
#define WALKER_TEST_HAS_PIPELINE 1
#endif

namespace {

engine::SkinnedVertex Weighted(float x, float y, float z, float w) {
  engine::SkinnedVertex vertex;
  vertex.weights = glm::vec4(x, y, z, w);
  return vertex;
}

TEST(SkinInfluences, CountsUpToTheLastNonZeroWeight) {
  EXPECT_EQ(engine::VertexInfluences(Weighted(1.0f, 0.0f, 0.0f, 0.0f)), 1);
  EXPECT_EQ(engine::VertexInfluences(Weighted(0.5f, 0.5f, 0.0f, 0.0f)), 2);
  EXPECT_EQ(engine::VertexInfluences(Weighted(0.0f, 1.0f, 0.0f, 0.0f)), 2);
  EXPECT_EQ(engine::VertexInfluences(Weighted(0.5f, 0.25f, 0.25f, 0.0f)), 3);
  EXPECT_EQ(engine::VertexInfluences(Weighted(0.25f, 0.25f, 0.25f, 0.25f)), 4);
}

TEST(SkinInfluences, TheRecomputedFourthWeightDecides) {
  // The stored fourth weight is ignored, as in the shaders: what is left of 1 goes to bone 4.
  EXPECT_EQ(engine::VertexInfluences(Weighted(1.0f, 0.0f, 0.0f, 0.7f)), 1);
  // A weight just under 1 leaves a remainder for the fourth bone, so it is not rigid.
  EXPECT_EQ(engine::VertexInfluences(Weighted(0.9999f, 0.0f, 0.0f, 0.0f)), 4);
  // Weights that leave a remainder give it to the fourth bone.
  EXPECT_EQ(engine::VertexInfluences(Weighted(0.7f, 0.2f, 0.0f, 0.0f)), 4);
  // No weights at all: the whole vertex hangs on bone 4.
  EXPECT_EQ(engine::VertexInfluences(Weighted(0.0f, 0.0f, 0.0f, 0.0f)), 4);
}

TEST(SkinInfluences, PartTakesTheNarrowestVariantThatFitsEveryVertex) {
  engine::ModelData model;
  model.vertices = {Weighted(1, 0, 0, 0),
                    Weighted(1, 0, 0, 0),  // part 0: rigid
                    Weighted(1, 0, 0, 0),
                    Weighted(0.5f, 0.5f, 0, 0),  // part 1: two bones
                    Weighted(0.5f, 0.25f, 0.25f, 0),
                    Weighted(1, 0, 0, 0)};  // part 2: three
  model.indices = {0, 1, 0, 1, 2, 0, 3};
  auto part = [](uint32_t firstVertex, uint32_t firstIndex, uint32_t indexCount) {
    engine::MeshPart p;
    p.firstVertex = firstVertex;
    p.firstIndex = firstIndex;
    p.indexCount = indexCount;
    p.vertexCount = 2;  // deliberately not what the indices reach: the indices decide
    return p;
  };
  EXPECT_EQ(engine::PartSkinVariant(model, part(0, 0, 2)), 1);
  EXPECT_EQ(engine::PartSkinVariant(model, part(2, 0, 2)), 2);
  EXPECT_EQ(engine::PartSkinVariant(model, part(4, 0, 2)), 4) << "three bones round up to four";
  EXPECT_EQ(engine::PartSkinVariant(model, part(0, 0, 0)), 1) << "an empty part fetches nothing";
  EXPECT_EQ(engine::PartSkinVariant(model, part(0, 5, 2)), 2) << "index 3 names the 2-bone vertex";
  // A part whose indices leave the vertices, or whose index range leaves the indices, gets the
  // full blend, and nothing past either end is read.
  EXPECT_EQ(engine::PartSkinVariant(model, part(4, 2, 3)), 4);
  EXPECT_EQ(engine::PartSkinVariant(model, part(0xFFFFFFF0u, 0, 2)), 4);
  EXPECT_EQ(engine::PartSkinVariant(model, part(0, 5, 3)), 4);
  EXPECT_EQ(engine::PartSkinVariant(model, part(0, 0xFFFFFFFFu, 2)), 4);
}

TEST(SkinInfluences, RobotIsMostlyRigidParts) {
#ifndef WALKER_TEST_HAS_PIPELINE
  GTEST_SKIP() << "the content pipeline is not built";
#else
  const std::string path = std::string(WALKER_SHARED_ASSETS) + "/robot.glb";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared test asset missing: " << path;
  const engine::ModelData robot = pipeline::CompileModel(path);
  int counts[5] = {0, 0, 0, 0, 0};
  size_t rigidVertices = 0;
  for (const engine::MeshPart& part : robot.parts) {
    const int variant = engine::PartSkinVariant(robot, part);
    ++counts[variant];
    if (variant == 1) rigidVertices += part.vertexCount;
  }
  // Counted independently from the file's WEIGHTS_0 accessors: 15 of the 19 primitives have every
  // vertex on one joint, the other 4 (the bending limbs) have vertices on up to four.
  EXPECT_EQ(counts[1], 15);
  EXPECT_EQ(counts[2], 0);
  EXPECT_EQ(counts[4], 4);
  EXPECT_EQ(rigidVertices, 6110u);
#endif
}

}  // namespace
