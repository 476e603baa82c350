// The gems of the collecting round: taken when the hero's capsule comes near, each once; the clock
// stops at the last one; Restart() puts them back. The world's gems all sit where the hero can
// reach them: over the ground or a surface the jump reaches. No GL context needed.

#include <gtest/gtest.h>

#include "game/collectibles.h"
#include "game/collision_world.h"
#include "game/world_layout.h"

namespace {

using walker::Capsule;
using walker::Collectibles;

TEST(GameCollectibles, TakenWithinReachOnceAndTheClockStopsAtTheLast) {
  Collectibles gems;
  gems.Reset({{0, 0.6f, 2}, {0, 1.5f, 4}});
  const Capsule capsule;
  gems.Update({0, 0, 0}, capsule, 0.5f);
  EXPECT_EQ(gems.Collected(), 0);
  gems.Update({0, 0, 2 - Collectibles::kPickupReach - 0.01f}, capsule, 0.5f);
  EXPECT_EQ(gems.Collected(), 0);  // just out of reach
  gems.Update({0, 0, 2 - Collectibles::kPickupReach + 0.01f}, capsule, 0.5f);
  EXPECT_EQ(gems.Collected(), 1);
  EXPECT_TRUE(gems.Taken(0));
  gems.Update({0, 0, 2}, capsule, 0.5f);
  EXPECT_EQ(gems.Collected(), 1);  // each gem counts once
  EXPECT_FALSE(gems.Finished());
  // The second floats 1.5 m up: the capsule reaches it anywhere from its feet to its head.
  gems.Update({0, 0, 4}, capsule, 0.5f);
  EXPECT_TRUE(gems.Finished());
  EXPECT_FLOAT_EQ(gems.Elapsed(), 2.5f);
  gems.Update({0, 0, 4}, capsule, 3.0f);
  EXPECT_FLOAT_EQ(gems.Elapsed(), 2.5f);  // stopped
  gems.Restart();
  EXPECT_EQ(gems.Collected(), 0);
  EXPECT_FALSE(gems.Taken(1));
  EXPECT_EQ(gems.Elapsed(), 0.0f);
}

TEST(GameCollectibles, TheWorldsGemsFloatOverSurfacesWithinAJumpOfTheGround) {
  const walker::WorldLayout layout = walker::MakeWorldLayout();
  walker::CollisionWorld world;
  world.Build(layout, walker::kWorldHalfSize);
  ASSERT_GE(layout.collectibles.size(), 6u);
  int raised = 0;
  for (const glm::vec3& gem : layout.collectibles) {
    const walker::GroundHit below = world.GroundBelow(gem, 3.0f);
    ASSERT_TRUE(below.hit);
    EXPECT_NEAR(gem.y - below.height, 0.6f, 1e-4f);  // floating over what it sits on
    EXPECT_LE(below.height, 1.3f);  // the landing's height, or a crate's the jump reaches
    if (below.height > 0.5f) ++raised;
    EXPECT_LE(world.Penetration(glm::vec3(gem.x, below.height, gem.z), Capsule{}), 1e-4f)
        << "the hero cannot stand at the gem " << gem.x << "," << gem.z;
  }
  EXPECT_GE(raised, 3);  // some on crates and at the top of the steps
}

}  // namespace
