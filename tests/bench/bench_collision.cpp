// The hero's collision step against every prop of the demo's world: one 60 Hz step at run speed
// (CollisionWorld::Move plus the penetration the controller records), in the open, sliding along
// a crate and climbing the steps; the follow camera's sphere cast; two point ground queries (one
// per foot, as the foot IK asks); and all of them together in one whole hero step. Figures and
// the command: docs/demo.md.

#include <benchmark/benchmark.h>

#include <cmath>

#include "game/character_controller.h"
#include "game/collision_world.h"
#include "game/follow_camera.h"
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

void BM_CollisionStepClimbingTheSteps(benchmark::State& state) {
  RunSteps(state, glm::vec3(walker::kClimbX, 0.0f, walker::kClimbStartZ - 1.0f),
           glm::vec3(0.0f, 0.0f, 1.4f));
}
BENCHMARK(BM_CollisionStepClimbingTheSteps);

// The camera's cast from the look-at point to an eye 5 m behind, turning a little each time: in
// the open (argument 0) and from beside a pillar that blocks it (argument 1).
void BM_CameraCast(benchmark::State& state) {
  walker::CollisionWorld world;
  world.Build(walker::MakeWorldLayout(), walker::kWorldHalfSize);
  const bool blocked = state.range(0) == 1;
  const glm::vec3 lookAt = blocked ? glm::vec3(4.5f, 1.2f, 7.0f) : glm::vec3(0.0f, 1.2f, -8.0f);
  float yaw = 0.0f;
  for (auto _ : state) {
    yaw += 0.01f;
    const glm::vec3 toEye(-std::sin(yaw) * 0.95f, 0.3f, -std::cos(yaw) * 0.95f);
    benchmark::DoNotOptimize(world.SphereCast(lookAt, glm::normalize(toEye), 5.0f, 0.2f));
    if (yaw > 0.6f) yaw = -0.6f;  // the pillar stays behind the look-at point
  }
}
BENCHMARK(BM_CameraCast)->Arg(0)->Arg(1);

// Two point queries under the feet, on the steps.
void BM_GroundBelowTwoFeet(benchmark::State& state) {
  walker::CollisionWorld world;
  world.Build(walker::MakeWorldLayout(), walker::kWorldHalfSize);
  const glm::vec3 pelvis(walker::kClimbX, 0.9f, walker::kClimbStartZ + 0.6f);
  for (auto _ : state) {
    benchmark::DoNotOptimize(world.GroundBelow(pelvis + glm::vec3(-0.1f, 0, 0.15f), 1.5f));
    benchmark::DoNotOptimize(world.GroundBelow(pelvis + glm::vec3(0.1f, 0, -0.15f), 1.5f));
  }
}
BENCHMARK(BM_GroundBelowTwoFeet);

// One whole 60 Hz hero step as the game runs it: the controller's move with its penetration
// record, the follow camera's update with its cast, and the two feet's ground queries; up the
// steps and onto the landing, then back to the start.
void BM_HeroStepOnTheSteps(benchmark::State& state) {
  walker::CollisionWorld world;
  world.Build(walker::MakeWorldLayout(), walker::kWorldHalfSize);
  const walker::Capsule capsule;
  const glm::vec3 start(walker::kClimbX, 0.0f, walker::kClimbStartZ - 1.0f);
  walker::CharacterController controller;
  controller.SetCollision(&world, capsule);
  controller.Teleport(start, 0.0f);
  walker::FollowCamera camera;
  camera.SetCollision(&world);
  camera.Snap(start);
  const walker::MovementTuning tuning;
  walker::MoveIntent intent;
  intent.move = {0.0f, 1.0f};
  const float dt = 1.0f / 60.0f;
  int step = 0;
  for (auto _ : state) {
    controller.Update(intent, tuning, dt);
    camera.Update(controller.Position(), dt);
    const glm::vec3 hips = controller.Position() + glm::vec3(0.0f, 0.9f, 0.0f);
    benchmark::DoNotOptimize(world.GroundBelow(hips + glm::vec3(-0.1f, 0, 0), 1.5f));
    benchmark::DoNotOptimize(world.GroundBelow(hips + glm::vec3(0.1f, 0, 0), 1.5f));
    if (++step == 180) {  // three seconds: up the steps and onto the landing
      controller.Teleport(start, 0.0f);
      camera.Snap(start);
      step = 0;
    }
  }
}
BENCHMARK(BM_HeroStepOnTheSteps);

}  // namespace

BENCHMARK_MAIN();
