// Crowds: instances share one model but animate independently; the crowd poses a character
// exactly as AnimatedModel does; the multithreaded update gives the single-threaded bits; the
// worker pool covers every item once.

#include <atomic>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "engine/animation/animated_model.h"
#include "engine/animation/crowd.h"
#include "engine/animation/crowd_workers.h"
#include "unit/animation_rig.h"
#if __has_include("tools/pipeline/pipeline.h")
#include "tools/pipeline/pipeline.h"
#define WALKER_TEST_HAS_PIPELINE 1
#endif

namespace {

bool SamePalette(const engine::Crowd& crowd, size_t a, size_t b) {
  return std::memcmp(crowd.Palette(a), crowd.Palette(b),
                     sizeof(engine::AffineTransform) * crowd.BoneCount()) == 0;
}

glm::mat4 At(float x) {
  return glm::translate(glm::mat4(1.0f), glm::vec3(x, 0, 0));
}

// A crowd with a mix of clips, phases and speeds, the same for every call.
void Populate(engine::Crowd& crowd, size_t count) {
  const int clips = crowd.ClipCount();
  for (size_t i = 0; i < count; ++i) {
    const int clip = static_cast<int>(i % clips);
    crowd.Add(clip, 0.037f * i, 0.6f + 0.01f * (i % 70), At(static_cast<float>(i)));
  }
}

TEST(Crowd, SameTimeGivesSamePaletteDifferentTimesDiffer) {
  engine::Crowd crowd(rig::ArmModel());
  const size_t a = crowd.Add(0, 0.25f, 1.0f, At(0));
  const size_t b = crowd.Add(0, 0.25f, 1.0f, At(5));  // same clip and time, elsewhere
  const size_t c = crowd.Add(0, 0.6f, 1.0f, At(0));   // same clip, another phase
  const size_t d = crowd.Add(0, 0.25f, 1.5f, At(0));  // same phase, another speed
  EXPECT_TRUE(SamePalette(crowd, a, b));
  EXPECT_FALSE(SamePalette(crowd, a, c));
  EXPECT_TRUE(SamePalette(crowd, a, d));  // speed has not acted yet
  for (int frame = 0; frame < 30; ++frame) crowd.Update(1.0f / 60.0f);
  EXPECT_TRUE(SamePalette(crowd, a, b));
  EXPECT_FALSE(SamePalette(crowd, a, c));
  EXPECT_FALSE(SamePalette(crowd, a, d));
  EXPECT_NEAR(crowd.Instance(d).clip.time, 0.25f + 1.5f * 0.5f, 1e-4f);
  // World matrices belong to the instance and are not part of its palette.
  EXPECT_NE(crowd.World(a), crowd.World(b));

  // Moving one instance to another clip leaves the others alone.
  std::vector<engine::AffineTransform> before(crowd.Palette(b),
                                              crowd.Palette(b) + crowd.BoneCount());
  ASSERT_TRUE(crowd.Play(a, 2, 0.3f));
  crowd.Update(0.0f);
  EXPECT_EQ(
      std::memcmp(before.data(), crowd.Palette(b), sizeof(engine::AffineTransform) * before.size()),
      0);
  EXPECT_FALSE(SamePalette(crowd, a, b));
}

TEST(Crowd, PosesExactlyLikeAnimatedModel) {
  auto data = rig::ArmModel();
  engine::Crowd crowd(data);
  engine::AnimatedModel model(nullptr);
  model.Load(data);
  for (int clip = 0; clip < crowd.ClipCount(); ++clip) {
    for (float time : {0.0f, 0.3f, 1.1f, 1.9f}) {
      const size_t i = crowd.Add(clip, time, 1.0f, glm::mat4(1.0f));
      ASSERT_TRUE(model.Play(clip));
      model.Seek(time);
      model.UpdateAnimation();
      const auto& expected = model.BonesAnimation();
      ASSERT_EQ(expected.size(), crowd.BoneCount());
      for (size_t bone = 0; bone < expected.size(); ++bone) {
        EXPECT_EQ(engine::ToMat4(crowd.Palette(i)[bone]), expected[bone])
            << "clip " << clip << " time " << time;
      }
    }
  }
  // An instance with no clip shows the bind pose: every palette matrix is identity.
  const size_t bind = crowd.Add(-1, 0.0f, 1.0f, glm::mat4(1.0f));
  for (size_t bone = 0; bone < crowd.BoneCount(); ++bone) {
    EXPECT_LT(rig::MaxDifference(engine::ToMat4(crowd.Palette(bind)[bone]), glm::mat4(1.0f)),
              1e-5f);
  }
}

void ExpectThreadedMatchesSingle(std::shared_ptr<const engine::ModelData> model, size_t count,
                                 int frames) {
  engine::Crowd single(model, count), threaded(model, count), three(model, count);
  Populate(single, count);
  Populate(threaded, count);
  Populate(three, count);
  engine::CrowdWorkers two(2), pool3(3);
  for (int frame = 0; frame < frames; ++frame) {
    const float step = frame % 7 == 3 ? 0.1f : 1.0f / 60.0f;
    single.Update(step);
    threaded.Update(step, &two);
    three.Update(step, &pool3);
    if (frame == frames / 2) {  // a clip change mid-run, on every crowd alike
      for (engine::Crowd* crowd : {&single, &threaded, &three}) crowd->Play(count / 2, 0, 0.4f);
    }
  }
  const size_t bytes = sizeof(engine::AffineTransform) * count * single.BoneCount();
  EXPECT_EQ(std::memcmp(single.Palettes(), threaded.Palettes(), bytes), 0);
  EXPECT_EQ(std::memcmp(single.Palettes(), three.Palettes(), bytes), 0);
  for (size_t i = 0; i < count; ++i) {
    ASSERT_EQ(single.Instance(i).clip.time, threaded.Instance(i).clip.time) << i;
  }
  // The crowd really moved: instances on the same clip at different phases differ.
  const int clips = single.ClipCount();
  EXPECT_FALSE(SamePalette(single, 0, static_cast<size_t>(clips)));
}

TEST(Crowd, MultithreadedUpdateEqualsSingleThreadedBitForBit) {
  ExpectThreadedMatchesSingle(rig::ArmModel(), 1000, 40);
}

TEST(Crowd, MultithreadedUpdateEqualsSingleThreadedOnRobot) {
#ifndef WALKER_TEST_HAS_PIPELINE
  GTEST_SKIP() << "the content pipeline is not built";
#else
  const std::string path = std::string(WALKER_SHARED_ASSETS) + "/robot.glb";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared test asset missing: " << path;
  auto model = std::make_shared<engine::ModelData>(pipeline::CompileModel(path));
  ASSERT_GE(model->skeleton.Animations().size(), 2u);
  ExpectThreadedMatchesSingle(model, 300, 20);
#endif
}

// A broken skeleton cannot reach a Crowd: AnimatedModelData::Build refuses it
// (animation_pose_test).
TEST(Crowd, RefusesMissingModelsAndUnknownClipsOrInstances) {
  EXPECT_THROW(engine::Crowd(nullptr), std::invalid_argument);
  engine::Crowd crowd(rig::ArmModel());
  EXPECT_FALSE(crowd.Play(0, 0, 0.0f));  // no such instance yet
  crowd.Add(0, 0.0f, 1.0f, glm::mat4(1.0f));
  EXPECT_FALSE(crowd.Play(0, 99, 0.0f));
  EXPECT_FALSE(crowd.Instance(0).clip.Active());
}

TEST(Crowd, BytesPerInstanceCountsPaletteWorldAndCursors) {
  engine::Crowd crowd(rig::ArmModel());
  // 3 bones of 3x4 palette, one world matrix, three tracks in the largest clip (a cursor each),
  // two lane groups (a rotation, and a translation with a scale) and the step clip's three tracks,
  // which no lane holds, listed.
  EXPECT_EQ(crowd.BytesPerInstance(),
            sizeof(engine::CrowdInstance) + 3 * sizeof(engine::AffineTransform) +
                sizeof(glm::mat4) + sizeof(uint32_t) * 3 +
                2 * (sizeof(engine::TrackLaneGroup) + sizeof(engine::TrackLaneValues)) +
                sizeof(uint32_t) * 3);
}

TEST(CrowdWorkers, EveryItemRunsExactlyOnce) {
  for (int threads : {1, 2, 4}) {
    engine::CrowdWorkers workers(threads);
    EXPECT_EQ(workers.ThreadCount(), threads);
    for (size_t count : {size_t{0}, size_t{1}, size_t{63}, size_t{1000}}) {
      std::vector<std::atomic<int>> hits(count);
      struct Context {
        std::vector<std::atomic<int>>* hits;
        std::atomic<int> badThread{0};
        int threads;
      } context{&hits, {}, threads};
      for (int run = 0; run < 3; ++run) {
        workers.Run(
            [](void* raw, size_t begin, size_t end, int thread) {
              auto& ctx = *static_cast<Context*>(raw);
              if (thread < 0 || thread >= ctx.threads) ctx.badThread.fetch_add(1);
              for (size_t i = begin; i < end; ++i) (*ctx.hits)[i].fetch_add(1);
            },
            &context, count, 10);
      }
      for (size_t i = 0; i < count; ++i) ASSERT_EQ(hits[i].load(), 3) << i;
      EXPECT_EQ(context.badThread.load(), 0);
    }
  }
}

// Jobs at a steady frame-like rate make the workers sleep until shortly before the next one and
// then wait awake for it; irregular gaps make the prediction miss. Either way every item runs
// exactly once, and a pool destroyed while its worker waits awake for a job still shuts down.
TEST(CrowdWorkers, PredictedAndMissedJobsRunEveryItemOnce) {
  constexpr size_t kCount = 500;
  std::vector<std::atomic<int>> hits(kCount);
  auto job = [](void* raw, size_t begin, size_t end, int) {
    auto& counts = *static_cast<std::vector<std::atomic<int>>*>(raw);
    for (size_t i = begin; i < end; ++i) counts[i].fetch_add(1);
  };
  int runs = 0;
  {
    engine::CrowdWorkers workers(2);
    for (int round = 0; round < 40; ++round) {
      // 20 rounds 4 ms apart (predicted), then gaps of 0 to 8 ms (often mispredicted).
      const int gapUs = round < 20 ? 4000 : (round * 2713) % 8000;
      std::this_thread::sleep_for(std::chrono::microseconds(gapUs));
      workers.Run(job, &hits, kCount, 7);
      ++runs;
    }
    // Destroyed 3 ms after the last job: inside the window where the worker waits awake.
    std::this_thread::sleep_for(std::chrono::microseconds(3000));
  }
  for (size_t i = 0; i < kCount; ++i) ASSERT_EQ(hits[i].load(), runs) << i;
}

}  // namespace
