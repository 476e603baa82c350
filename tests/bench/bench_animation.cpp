// The cost of one character's animation update (sampling, hierarchy and palette) in ns per joint,
// for the chapter's reference sampler and for the default interpolating sampler, in one run.
//
// The character is synthetic and shaped like robot.glb: 43 joints (a spine with a head, two arms
// and two legs of several joints each), a translation, rotation and scale track per joint with 300
// linear keys each (10 s at 30 keys per second), and the matching keyframe list for the reference.
// Each iteration is one 60 Hz Update of a looping clip. When the content pipeline is built and the
// shared test assets are present, the same runs on robot.glb (44 bones, Robot_Walking), compiled
// with the default key reduction and, for comparison, with every key, then written and read back
// as the runtime loads it (its keys quantised where the writer chose to).

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>
#include <glm/gtc/matrix_transform.hpp>

#include "engine/animation/animated_model.h"
#include "engine/animation/pose.h"
#if __has_include("tools/pipeline/pipeline.h")
#include "engine/content/model_reader.h"
#include "tools/pipeline/model_writer.h"
#include "tools/pipeline/pipeline.h"
#define WALKER_BENCH_HAS_PIPELINE 1
#endif

namespace {

constexpr int kJoints = 43;
constexpr int kKeys = 300;
constexpr float kKeyRate = 30.0f;

std::shared_ptr<const engine::ModelData> SyntheticCharacter() {
  auto model = std::make_shared<engine::ModelData>();
  engine::RawAnimatedModel skeleton;
  // Joint 0 is the hips; 1-6 the spine to the head; the rest are five limbs of 7-8 joints hanging
  // from spine joints or the hips, each a chain.
  const int limbRoots[] = {0, 0, 3, 3, 5};
  skeleton.bonesParent.push_back(engine::kNoParent);
  for (int i = 1; i <= 6; ++i) skeleton.bonesParent.push_back(i - 1);
  for (int limb = 0; static_cast<int>(skeleton.bonesParent.size()) < kJoints;
       limb = (limb + 1) % 5) {
    int parent = limbRoots[limb];
    for (int j = 0; j < 8 && static_cast<int>(skeleton.bonesParent.size()) < kJoints; ++j) {
      skeleton.bonesParent.push_back(parent);
      parent = static_cast<int>(skeleton.bonesParent.size()) - 1;
    }
  }
  for (int i = 0; i < kJoints; ++i) {
    skeleton.boneNames.push_back("joint" + std::to_string(i));
    engine::BoneTransform bind;
    bind.translation = glm::vec3(0.0f, 0.1f, 0.02f * (i % 3));
    skeleton.bonesBindPose.push_back(bind);
  }
  std::vector<glm::mat4> local(kJoints), absolute(kJoints);
  engine::PoseToMatrices(skeleton.bonesBindPose.data(), nullptr, kJoints, local.data());
  engine::LocalToAbsolute(skeleton.bonesParent.data(), local.data(), kJoints, glm::mat4(1.0f),
                          absolute.data());
  for (const glm::mat4& m : absolute) skeleton.bonesInverseBindPose.push_back(glm::inverse(m));

  engine::AnimationData clip;
  clip.name = "walk";
  clip.duration = (kKeys - 1) / kKeyRate;
  for (int joint = 0; joint < kJoints; ++joint) {
    for (engine::TrackTarget target :
         {engine::TrackTarget::kTranslation, engine::TrackTarget::kRotation,
          engine::TrackTarget::kScale}) {
      std::vector<float> times;
      std::vector<glm::vec4> values;
      for (int k = 0; k < kKeys; ++k) {
        const float t = k / kKeyRate;
        const float phase = t * 6.2831853f / clip.duration * 4.0f + joint;
        times.push_back(t);
        if (target == engine::TrackTarget::kRotation) {
          const glm::quat q =
              glm::angleAxis(0.5f * std::sin(phase), glm::normalize(glm::vec3(1, joint % 2, 0.5f)));
          values.emplace_back(q.x, q.y, q.z, q.w);
        } else if (target == engine::TrackTarget::kTranslation) {
          values.emplace_back(0.01f * std::sin(phase), 0.1f, 0.01f * std::cos(phase), 0);
        } else {
          values.emplace_back(1.0f + 0.01f * std::sin(phase), 1.0f, 1.0f, 0);
        }
      }
      engine::AddTrack(clip, uint32_t(joint), target, engine::Interpolation::kLinear, times,
                       values);
    }
  }
  // The chapter's keyframes: every joint's full transform at every key time, sorted by time.
  for (int k = 0; k < kKeys; ++k) {
    for (int joint = 0; joint < kJoints; ++joint) {
      engine::Keyframe key;
      key.time = k / kKeyRate;
      key.bone = joint;
      key.transform.translation = glm::vec3(clip.Values(clip.tracks[joint * 3])[k]);
      key.transform.rotation = clip.Values(clip.tracks[joint * 3 + 1])[k];
      key.transform.scale = glm::vec3(clip.Values(clip.tracks[joint * 3 + 2])[k]);
      clip.keyframes.push_back(key);
    }
  }
  skeleton.animations.push_back(std::move(clip));
  model->skeleton = engine::AnimatedModelData::Build(std::move(skeleton), "synthetic character");
  return model;
}

// read4x4: also read the 4x4 forms (BonesAbsolute, BonesAnimation) after each update, as
// attachments, the debug draw or CPU skinning would.
void RunUpdates(benchmark::State& state, std::shared_ptr<const engine::ModelData> data,
                const std::string& clip, engine::SamplerKind kind, bool crossFade,
                bool read4x4 = false) {
  engine::AnimatedModel model(nullptr);
  model.Load(std::move(data));
  model.SetSampler(kind);
  if (!model.Play(clip, true)) {
    state.SkipWithError(("no clip " + clip).c_str());
    return;
  }
  const int clipIndex = model.CurrentClip();
  engine::GameTime step;
  step.elapsed = 1.0 / 60.0;
  for (auto _ : state) {
    if (crossFade && !model.Fading()) model.CrossFade(clipIndex, 1.0f);
    model.Update(step);
    benchmark::DoNotOptimize(model.AffinePalette().data());  // what the skinning effect uploads
    if (read4x4) {
      benchmark::DoNotOptimize(model.BonesAbsolute().data());
      benchmark::DoNotOptimize(model.BonesAnimation().data());
    }
    benchmark::ClobberMemory();
  }
  const double joints = static_cast<double>(model.BoneCount());
  state.counters["joints"] = joints;
  // Seconds per joint update, printed with an SI prefix (e.g. "25.1ns").
  state.counters["per_joint"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * joints,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

const std::shared_ptr<const engine::ModelData>& Synthetic() {
  static const std::shared_ptr<const engine::ModelData> model = SyntheticCharacter();
  return model;
}

void BM_ReferenceSampler(benchmark::State& state) {
  RunUpdates(state, Synthetic(), "walk", engine::SamplerKind::kReference, false);
}
void BM_DefaultSampler(benchmark::State& state) {
  RunUpdates(state, Synthetic(), "walk", engine::SamplerKind::kInterpolating, false);
}
void BM_DefaultSamplerCrossFade(benchmark::State& state) {
  RunUpdates(state, Synthetic(), "walk", engine::SamplerKind::kInterpolating, true);
}

#ifdef WALKER_BENCH_HAS_PIPELINE
// robot.glb, compiled once with the default key reduction (reduced) or with every key; null when
// the shared assets are absent.
std::shared_ptr<const engine::ModelData> CompileRobot(float keyTolerance) {
  const std::filesystem::path path = std::filesystem::path(WALKER_SHARED_ASSETS) / "robot.glb";
  if (!std::filesystem::exists(path)) return nullptr;
  pipeline::CompileOptions options;
  options.keyTolerance = keyTolerance;
  // Written and read back, so the clips are what the runtime loads (quantised keys).
  const std::vector<uint8_t> bytes =
      pipeline::WriteModel(pipeline::CompileModel(path.string(), nullptr, options));
  return std::make_shared<const engine::ModelData>(
      engine::ReadModel(bytes.data(), bytes.size(), "robot.model"));
}

const std::shared_ptr<const engine::ModelData>& Robot(bool reduced) {
  static const std::shared_ptr<const engine::ModelData> robot =
      CompileRobot(pipeline::kDefaultKeyTolerance);
  static const std::shared_ptr<const engine::ModelData> everyKey = CompileRobot(0.0f);
  return reduced ? robot : everyKey;
}

void RunRobot(benchmark::State& state, engine::SamplerKind kind, bool reduced = true,
              bool read4x4 = false) {
  if (!Robot(reduced)) {
    state.SkipWithError("robot.glb not found in the shared test assets");
    return;
  }
  RunUpdates(state, Robot(reduced), "Robot_Walking", kind, false, read4x4);
}
void BM_RobotWalkingReference(benchmark::State& state) {
  RunRobot(state, engine::SamplerKind::kReference);
}
void BM_RobotWalkingDefault(benchmark::State& state) {
  RunRobot(state, engine::SamplerKind::kInterpolating);
}
void BM_RobotWalkingEveryKey(benchmark::State& state) {
  RunRobot(state, engine::SamplerKind::kInterpolating, false);
}
void BM_RobotWalkingWith4x4(benchmark::State& state) {
  RunRobot(state, engine::SamplerKind::kInterpolating, true, true);
}
// The sampler alone (the rest pose copied, the sampled tracks evaluated) on one path, forced:
// 0 scalar, 1 SSE2 (four lanes), 2 AVX2 (eight lanes); reduced keys or every key.
void BM_RobotWalkingSamplerPath(benchmark::State& state) {
  using Path = engine::TrackSampler::Path;
  const bool reduced = state.range(0) != 0;
  const Path path = static_cast<Path>(state.range(1));
  if (!Robot(reduced)) {
    state.SkipWithError("robot.glb not found in the shared test assets");
    return;
  }
  if (!engine::TrackSampler::PathAvailable(path)) {
    state.SkipWithError("this CPU lacks the path");
    return;
  }
  const engine::ModelData& data = *Robot(reduced);
  const engine::PoseRig rig = engine::PoseRig::Build(data.skeleton);
  engine::ClipState clip;
  for (size_t c = 0; c < data.skeleton.Animations().size(); ++c) {
    if (data.skeleton.Animations()[c].name == "Robot_Walking") clip.clip = int(c);
  }
  clip.duration = data.skeleton.Animations()[size_t(clip.clip)].duration;
  clip.loop = true;
  engine::TrackSampler sampler;
  rig.Reserve(sampler);
  rig.BindSampler(sampler, clip.clip);
  sampler.SetPath(path);
  std::vector<engine::BoneTransform> pose(rig.BoneCount());
  for (auto _ : state) {
    clip.Advance(1.0f / 60.0f);
    engine::SampleClipPose(rig, clip, sampler, pose.data());
    benchmark::DoNotOptimize(pose.data());
    benchmark::ClobberMemory();
  }
  const double joints = static_cast<double>(rig.BoneCount());
  state.counters["per_joint"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * joints,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_RobotWalkingReference);
BENCHMARK(BM_RobotWalkingDefault);
BENCHMARK(BM_RobotWalkingEveryKey);
BENCHMARK(BM_RobotWalkingWith4x4);
BENCHMARK(BM_RobotWalkingSamplerPath)
    ->ArgsProduct({{1, 0}, {0, 1, 2}})
    ->ArgNames({"reduced", "path"});
#endif

BENCHMARK(BM_ReferenceSampler);
BENCHMARK(BM_DefaultSampler);
BENCHMARK(BM_DefaultSamplerCrossFade);

}  // namespace

BENCHMARK_MAIN();
