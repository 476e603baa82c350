// Foot IK's cost per step: the hero's whole animation update (sampling, the pass, the palette)
// without a solver and with FootIk over the demo world's ground query, idle and walking. The
// difference is what IK adds to a step. Figures and the command: docs/demo.md.

#include <benchmark/benchmark.h>

#include <memory>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/animation/animated_model.h"
#include "engine/animation/foot_ik.h"
#include "engine/animation/leg_finder.h"
#include "engine/content/content_manager.h"
#include "game/collision_ground.h"
#include "game/collision_world.h"
#include "game/world_layout.h"

namespace {

void RunHeroSteps(benchmark::State& state, const char* clip, bool footIk) {
  engine::ContentManager content(WALKER_CONTENT_DIR);
  std::shared_ptr<const engine::ModelData> hero;
  try {
    hero = content.Load<engine::ModelData>("hero");
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  walker::CollisionWorld world;
  world.Build(walker::MakeWorldLayout(), walker::kWorldHalfSize);
  const walker::CollisionGround ground(&world);
  engine::AnimatedModel model(nullptr);
  model.Load(hero);
  model.Play(clip);
  engine::FootIk ik;
  if (footIk) {
    ik.Bind(hero->skeleton, engine::FindLegs(hero->skeleton), hero->boundsMin.y);
    ik.SetGround(&ground);
    ik.SetWorld(glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -hero->boundsMin.y, 0.0f)));
    model.SetPoseSolver(&ik);
  }
  engine::GameTime step;
  step.elapsed = 1.0 / 60.0;
  for (auto _ : state) {
    ik.Advance(1.0f, true, 1.0f / 60.0f);
    model.Update(step);
    benchmark::DoNotOptimize(model.AffinePalette().data());
  }
  state.counters["bones"] = static_cast<double>(model.BoneCount());
}

void BM_HeroUpdateIdle(benchmark::State& state) {
  RunHeroSteps(state, "idle", false);
}
void BM_HeroUpdateIdleFootIk(benchmark::State& state) {
  RunHeroSteps(state, "idle", true);
}
void BM_HeroUpdateWalk(benchmark::State& state) {
  RunHeroSteps(state, "walk", false);
}
void BM_HeroUpdateWalkFootIk(benchmark::State& state) {
  RunHeroSteps(state, "walk", true);
}
BENCHMARK(BM_HeroUpdateIdle);
BENCHMARK(BM_HeroUpdateIdleFootIk);
BENCHMARK(BM_HeroUpdateWalk);
BENCHMARK(BM_HeroUpdateWalkFootIk);

}  // namespace

BENCHMARK_MAIN();
