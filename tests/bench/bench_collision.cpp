// The hero's collision step against every prop of the demo's world: one 60 Hz step at run speed
// (CollisionWorld::Move plus the penetration the controller records), in the open and sliding
// along a crate. Figures and the command: docs/demo.md.

#include <benchmark/benchmark.h>

#include <cmath>

#include "game/collision_world.h"
#include "game/world_layout.h"

namespace {

void RunSteps(benchmark::State& state, glm::vec3 start, glm::vec3 velocity) {
  walker::CollisionWorld world;
  world.Build(walker::MakeWorldLayout(), walker::kWorldHalfSize);
  const walker::Capsule capsule;
  const float dt = 1.0f / 60.0f;
  glm::vec3 feet = start;
  int step = 0;
  for (auto _ : state) {
    glm::vec3 v = velocity;
    feet = world.Move(feet, v * dt, capsule, &v);
    benchmark::DoNotOptimize(world.Penetration(feet, capsule));
    if (++step == 120) {  // two seconds, then back to the start, so every step is like the others
      feet = start;
      step = 0;
    }
  }
  state.counters["colliders"] = static_cast<double>(world.Colliders().size());
}

void BM_CollisionStepInTheOpen(benchmark::State& state) {
  RunSteps(state, glm::vec3(0.0f, 0.0f, -8.0f), glm::vec3(-3.5f, 0.0f, 0.0f));
}
BENCHMARK(BM_CollisionStepInTheOpen);

void BM_CollisionStepSlidingAlongACrate(benchmark::State& state) {
  const float heading = 80.0f * 3.14159265f / 180.0f;
  RunSteps(state, glm::vec3(1.2f, 0.0f, 3.2f),
           3.5f * glm::vec3(std::sin(heading), 0.0f, std::cos(heading)));
}
BENCHMARK(BM_CollisionStepSlidingAlongACrate);

}  // namespace

BENCHMARK_MAIN();
