// Clip rest poses (clip_rest_pose.h): applying a clip's held tracks once and skipping them every
// frame, on the sampler's scalar, SSE2 and AVX2 paths (as the CPU has them), gives the bits of
// sampling every track on the scalar path, for every clip of the shared assets and the hero as
// the runtime loads them (compiled with the default key reduction, written and read back), played
// forward at 60 Hz across loop wraps and sought backwards; and the pass that keeps a parent's
// model-space matrix in registers gives the bits of the products made one by one.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "engine/animation/clip_rest_pose.h"
#include "engine/animation/clip_state.h"
#include "engine/animation/pose.h"
#include "engine/animation/pose_rig.h"
#include "engine/animation/track_sampler.h"
#include "engine/content/content_error.h"
#include "engine/content/model_reader.h"
#include "unit/animation_rig.h"
#if __has_include("tools/pipeline/pipeline.h")
#include "tools/pipeline/model_writer.h"
#include "tools/pipeline/pipeline.h"
#define WALKER_TEST_HAS_PIPELINE 1
#endif

namespace {

template <typename T>
bool SameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(T) * a.size()) == 0;
}

// The pass as separate products, through memory: the reference for the register pass.
void PaletteOneByOne(const engine::PoseRig& rig, const std::vector<engine::BoneTransform>& pose,
                     std::vector<engine::AffineTransform>& absolute,
                     std::vector<engine::AffineTransform>& palette) {
  for (size_t i = 0; i < rig.BoneCount(); ++i) {
    const engine::AffineTransform local = engine::ToAffine(pose[i]);
    const int32_t parent = rig.Parents()[i];
    engine::Multiply(parent < 0 ? engine::AffineIdentity() : absolute[size_t(parent)], local,
                     &absolute[i]);
    engine::Multiply(absolute[i], rig.InverseBind()[i], &palette[i]);
  }
}

struct Counts {
  size_t tracks = 0, sampled = 0, samples = 0;
};

constexpr engine::TrackSampler::Path kLanePaths[] = {engine::TrackSampler::Path::kScalar,
                                                     engine::TrackSampler::Path::kSse2,
                                                     engine::TrackSampler::Path::kAvx2};

// Plays every clip of `model` with a sampler bound by the rig (the held tracks skipped) on each
// path the CPU has, and with one bound to every track on the scalar path, and expects the same
// pose and palette bits at every sample.
Counts ExpectRestPoseKeepsTheBits(const engine::ModelData& model, const std::string& label) {
  const engine::PoseRig rig = engine::PoseRig::Build(model.skeleton);
  const size_t bones = rig.BoneCount();
  Counts counts;
  std::vector<engine::BoneTransform> skipping(bones), everyTrack(bones);
  std::vector<engine::AffineTransform> absoluteA(bones), paletteA(bones), absoluteB(bones),
      paletteB(bones);
  for (size_t c = 0; c < model.skeleton.Animations().size(); ++c) {
    const engine::AnimationData& clip = model.skeleton.Animations()[c];
    const engine::ClipRestPose& rest = rig.Rest(int(c));
    counts.tracks += clip.tracks.size();
    counts.sampled += rest.sampledTracks.size();
    for (engine::TrackSampler::Path path : kLanePaths) {
      if (!engine::TrackSampler::PathAvailable(path)) continue;
      engine::TrackSampler fast, full;
      rig.BindSampler(fast, int(c));
      fast.SetPath(path);
      full.Bind(&clip);
      full.SetPath(engine::TrackSampler::Path::kScalar);
      engine::ClipState state;
      state.clip = int(c);
      state.duration = clip.duration;
      state.loop = true;
      const int frames = int(clip.duration * 60.0f * 2.2f) + 2;
      for (int f = 0; f < frames; ++f) {
        if (f == frames / 2) state.Seek(clip.duration * 0.3f);  // backwards: the cursors search
        engine::SampleClipPose(rig, state, fast, skipping.data());
        everyTrack.assign(rig.BindPose(), rig.BindPose() + bones);
        full.Sample(state.time, everyTrack.data(), bones);
        if (!SameBits(skipping, everyTrack)) {
          ADD_FAILURE() << "poses differ: " << label << " " << clip.name << " t=" << state.time;
          return counts;
        }

        engine::PoseToPalette(skipping.data(), nullptr, rig.Parents(), engine::AffineIdentity(),
                              rig.InverseBind(), bones, absoluteA.data(), paletteA.data(), &rest);
        PaletteOneByOne(rig, everyTrack, absoluteB, paletteB);
        if (!SameBits(absoluteA, absoluteB)) {
          ADD_FAILURE() << "model-space matrices differ: " << label << " " << clip.name
                        << " t=" << state.time;
          return counts;
        }
        if (!SameBits(paletteA, paletteB)) {
          ADD_FAILURE() << "palettes differ: " << label << " " << clip.name << " t=" << state.time;
          return counts;
        }
        ++counts.samples;
        state.Advance(1.0f / 60.0f);
      }
    }
  }
  std::printf("%s: %zu of %zu tracks sampled, %zu samples compared\n", label.c_str(),
              counts.sampled, counts.tracks, counts.samples);
  return counts;
}

TEST(ClipRestPose, AHeldTrackIsAppliedOnceAndTheOthersAreSampled) {
  // Bone 0: a rotation that turns (two keys). Bone 2: one held translation and nothing else.
  engine::RawAnimatedModel raw = rig::ArmSkeleton();
  engine::AnimationData clip;
  clip.name = "mixed";
  const glm::vec4 turned = rig::QuatXyzw(glm::angleAxis(0.7f, glm::vec3(0, 0, 1)));
  engine::AddTrack(clip, 0, engine::TrackTarget::kRotation, engine::Interpolation::kLinear,
                   {0.0f, 1.0f}, {glm::vec4(0, 0, 0, 1), turned});
  engine::AddTrack(clip, 2, engine::TrackTarget::kTranslation, engine::Interpolation::kLinear,
                   {0.0f}, {glm::vec4(4, 5, 6, 0)});
  clip.duration = 1.0f;
  raw.animations.push_back(clip);
  const engine::AnimatedModelData model = engine::AnimatedModelData::Build(raw, "mixed");
  const engine::PoseRig rig = engine::PoseRig::Build(model);
  const engine::ClipRestPose& rest = rig.Rest(0);

  EXPECT_EQ(rest.sampledTracks, (std::vector<uint32_t>{0}));
  EXPECT_EQ(rest.sampled, (std::vector<uint8_t>{1, 0, 0}));
  EXPECT_EQ(rest.pose[2].translation, glm::vec3(4, 5, 6));
  EXPECT_EQ(rest.pose[1].translation, model.BonesBindPose()[1].translation);
  EXPECT_EQ(rest.local[2].rows[0].w, 4.0f);

  engine::TrackSampler sampler;
  rig.BindSampler(sampler, 0);
  engine::ClipState state;
  state.clip = 0;
  state.duration = 1.0f;
  state.time = 1.0f;
  std::vector<engine::BoneTransform> pose(3);
  engine::SampleClipPose(rig, state, sampler, pose.data());
  EXPECT_EQ(pose[0].rotation, turned);
  EXPECT_EQ(pose[2].translation, glm::vec3(4, 5, 6));
}

TEST(ClipRestPose, TwoTracksOfOneChannelAreRefusedWhenTheModelIsBuilt) {
  // glTF allows one channel per target; with two, which one the sampler's batched blends leave
  // would depend on their kinds, so the model is refused instead.
  engine::RawAnimatedModel raw = rig::ArmSkeleton();
  engine::AnimationData clip;
  clip.name = "twice";
  engine::AddTrack(clip, 1, engine::TrackTarget::kRotation, engine::Interpolation::kLinear,
                   {0.0f, 1.0f}, {glm::vec4(0, 0, 0, 1), glm::vec4(0, 0, 0, 1)});
  engine::AddTrack(clip, 1, engine::TrackTarget::kRotation, engine::Interpolation::kLinear, {0.0f},
                   {glm::vec4(0, 0, 0, 1)});
  clip.duration = 1.0f;
  raw.animations.push_back(clip);
  try {
    engine::AnimatedModelData::Build(raw, "twice.model");
    FAIL() << "two rotation tracks of one bone were accepted";
  } catch (const engine::ContentError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("twice.model"), std::string::npos) << message;
    EXPECT_NE(message.find("track 1 animates bone 1's rotation, as track 0 does"),
              std::string::npos)
        << message;
  }
}

// The arm rig with a clip that holds some tracks at one key: bone 0's rotation turns, its
// translation and bone 2's are held, bone 1's scale is held at a value of its own.
engine::ModelData ArmWithHeldTracks() {
  engine::RawAnimatedModel raw = rig::ArmSkeleton();
  engine::AnimationData clip;
  clip.name = "held";
  const glm::vec4 turned = rig::QuatXyzw(glm::angleAxis(0.7f, glm::vec3(0, 0, 1)));
  engine::AddTrack(clip, 0, engine::TrackTarget::kTranslation, engine::Interpolation::kLinear,
                   {0.0f}, {glm::vec4(0, 1, 0, 0)});
  engine::AddTrack(clip, 0, engine::TrackTarget::kRotation, engine::Interpolation::kLinear,
                   {0.0f, 0.5f, 1.0f}, {glm::vec4(0, 0, 0, 1), turned, glm::vec4(0, 0, 0, 1)});
  engine::AddTrack(clip, 1, engine::TrackTarget::kScale, engine::Interpolation::kLinear, {0.0f},
                   {glm::vec4(1, 2, 1, 0)});
  engine::AddTrack(clip, 2, engine::TrackTarget::kTranslation, engine::Interpolation::kLinear,
                   {0.25f}, {glm::vec4(1.5f, 0, 0, 0)});
  clip.duration = 1.0f;
  raw.animations.push_back(clip);
  engine::ModelData model;
  model.skeleton = engine::AnimatedModelData::Build(raw, "held");
  return model;
}

TEST(ClipRestPose, HandMadeClipsKeepTheirBits) {
  EXPECT_GT(ExpectRestPoseKeepsTheBits(*rig::ArmModel(), "arm").samples, 100u);
  const Counts held = ExpectRestPoseKeepsTheBits(ArmWithHeldTracks(), "arm, held tracks");
  EXPECT_EQ(held.sampled, 1u);
  EXPECT_EQ(held.tracks, 4u);
}

TEST(ClipRestPose, ACopiedSamplerOutlivesTheRigItWasBoundBy) {
  // A sampler keeps a pointer to its rig's list of tracks to sample; copies of a rig (a copied
  // Crowd copies its rig and its instances' samplers) share the lists, so the copy keeps working
  // after the original is gone (the sanitizer build would report a read of freed memory).
  const engine::ModelData model = ArmWithHeldTracks();
  auto original = std::make_unique<engine::PoseRig>(engine::PoseRig::Build(model.skeleton));
  engine::TrackSampler bound;
  original->BindSampler(bound, 0);
  bound.SetPath(engine::TrackSampler::Path::kScalar);  // the path that reads the list each sample
  const engine::PoseRig copy = *original;
  engine::TrackSampler copied = bound;
  original.reset();
  engine::ClipState state;
  state.clip = 0;
  state.duration = 1.0f;
  state.time = 0.5f;
  std::vector<engine::BoneTransform> pose(copy.BoneCount());
  engine::SampleClipPose(copy, state, copied, pose.data());
  EXPECT_EQ(pose[0].rotation, rig::QuatXyzw(glm::angleAxis(0.7f, glm::vec3(0, 0, 1))));
  EXPECT_EQ(pose[1].scale, glm::vec3(1, 2, 1));
}

#ifdef WALKER_TEST_HAS_PIPELINE
engine::ModelData LoadCompiled(const std::filesystem::path& source, const std::string& label) {
  const std::vector<uint8_t> bytes = pipeline::WriteModel(pipeline::CompileModel(source.string()));
  return engine::ReadModel(bytes.data(), bytes.size(), label);
}

TEST(ClipRestPose, SharedAssetClipsKeepTheirBits) {
  const std::filesystem::path assets(WALKER_SHARED_ASSETS);
  if (!std::filesystem::is_directory(assets)) {
    GTEST_SKIP() << "shared test assets not found at " << assets;
  }
  Counts all;
  for (const char* name : {"robot", "girl", "greenman", "rigged_figure"}) {
    const std::filesystem::path source = assets / (std::string(name) + ".glb");
    if (!std::filesystem::exists(source)) {
      ADD_FAILURE() << source << " is missing from the shared assets";
      continue;
    }
    const Counts counts = ExpectRestPoseKeepsTheBits(LoadCompiled(source, name), name);
    all.tracks += counts.tracks;
    all.sampled += counts.sampled;
  }
  // Else nothing was skipped, and the comparison measured a sampler against itself.
  EXPECT_LT(all.sampled * 2, all.tracks);
}

TEST(ClipRestPose, HeroClipsKeepTheirBits) {
  const std::filesystem::path hero = std::filesystem::path(WALKER_CONTENT_DIR) / "src" / "hero.glb";
  if (!std::filesystem::exists(hero)) {
    GTEST_SKIP() << "the generated hero is not at " << hero;
  }
  EXPECT_GT(ExpectRestPoseKeepsTheBits(LoadCompiled(hero, "hero"), "hero").samples, 0u);
}
#endif

}  // namespace
