// ThinKeys (walker --teach-keys, contentc plot --teach-keys) on the compiled hero: the thinned clip
// keeps N evenly spaced keys per track, its values are the authored clip's interpolated pose at
// those times, the chapter's keyframe list is rebuilt to match, and it still loads and plays.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "engine/animation/animated_model.h"
#include "engine/animation/key_thinning.h"
#include "engine/animation/reference_sampler.h"
#include "engine/animation/track_sampler.h"
#include "engine/content/model_reader.h"
#include "engine/content/skeleton_validation.h"

namespace {

std::shared_ptr<engine::ModelData> LoadHero() {
  const std::filesystem::path path = std::filesystem::path(WALKER_CONTENT_DIR) / "hero.model";
  if (!std::filesystem::exists(path)) return nullptr;
  return std::make_shared<engine::ModelData>(engine::ReadModelFile(path.string()));
}

const engine::AnimationData* Clip(const engine::ModelData& model, const char* name) {
  for (const engine::AnimationData& clip : model.skeleton.Animations())
    if (clip.name == name) return &clip;
  return nullptr;
}

TEST(KeyThinning, KeepsEvenKeysOnTheAuthoredCurve) {
  const auto hero = LoadHero();
  if (!hero) GTEST_SKIP() << "build the content target first";
  const engine::AnimationData* walk = Clip(*hero, "walk");
  ASSERT_NE(walk, nullptr);
  const int keys = 5;
  const engine::AnimationData thin = engine::ThinKeys(*walk, hero->skeleton, keys);

  EXPECT_EQ(thin.name, walk->name);
  EXPECT_EQ(thin.duration, walk->duration);
  ASSERT_EQ(thin.tracks.size(), walk->tracks.size());
  size_t animatedBones = 0;
  for (size_t b = 0; b < hero->skeleton.BoneCount(); ++b) {
    for (const engine::AnimationTrack& track : walk->tracks) {
      if (track.bone == b) {
        ++animatedBones;
        break;
      }
    }
  }
  EXPECT_EQ(thin.keyframes.size(), animatedBones * keys);
  for (size_t k = 1; k < thin.keyframes.size(); ++k) {
    EXPECT_LE(thin.keyframes[k - 1].time, thin.keyframes[k].time);
  }

  // At each new key time the thinned pose equals the authored clip's interpolated pose.
  const size_t bones = hero->skeleton.BoneCount();
  engine::TrackSampler authored, thinned;
  authored.Bind(walk);
  thinned.Bind(&thin);
  for (size_t t = 0; t < thin.tracks.size(); ++t) {
    const engine::AnimationTrack& track = thin.tracks[t];
    EXPECT_EQ(track.KeyCount(), size_t(keys));
    EXPECT_EQ(track.interpolation, engine::Interpolation::kLinear);
    EXPECT_EQ(track.bone, walk->tracks[t].bone);
    EXPECT_EQ(track.target, walk->tracks[t].target);
    const float* times = thin.Times(track);
    for (int k = 0; k < keys; ++k) {
      EXPECT_NEAR(times[k], walk->duration * k / (keys - 1), 1e-6f);
    }
  }
  for (int k = 0; k < keys; ++k) {
    const float time = walk->duration * k / (keys - 1);
    std::vector<engine::BoneTransform> a = engine::ToVector(hero->skeleton.BonesBindPose()), b = a;
    authored.Sample(time, a.data(), bones);
    thinned.Sample(time, b.data(), bones);
    for (size_t i = 0; i < bones; ++i) {
      EXPECT_NEAR(glm::length(a[i].translation - b[i].translation), 0.0f, 1e-5f) << i;
      EXPECT_NEAR(std::abs(glm::dot(a[i].rotation, b[i].rotation)), 1.0f, 1e-5f) << i;
    }
  }
  // Between keys the interpolated pose moves on while the chapter's snapped one holds the key.
  engine::ReferenceSampler snapped;
  std::vector<glm::mat4> atKey(bones), later(bones);
  const float step = walk->duration / (keys - 1);
  snapped.Sample(thin, step, hero->skeleton.BonesBindPose().data(), nullptr, bones, atKey.data());
  snapped.Sample(thin, 1.9f * step, hero->skeleton.BonesBindPose().data(), nullptr, bones,
                 later.data());
  for (size_t i = 0; i < bones; ++i) EXPECT_EQ(atKey[i], later[i]) << i;
}

TEST(KeyThinning, ThinnedModelsValidateAndPlay) {
  const auto hero = LoadHero();
  if (!hero) GTEST_SKIP() << "build the content target first";
  engine::RawAnimatedModel raw = hero->skeleton.ToRaw();
  for (engine::AnimationData& clip : raw.animations)
    clip = engine::ThinKeys(clip, hero->skeleton, 3);
  hero->skeleton = engine::AnimatedModelData::Build(std::move(raw), "thinned hero");
  EXPECT_EQ(engine::ValidateModel(*hero), "");
  engine::AnimatedModel model(nullptr);
  model.Load(hero);
  ASSERT_TRUE(model.Play("walk"));
  model.Seek(0.3f);
  model.UpdateAnimation();
  EXPECT_THROW(engine::ThinKeys(hero->skeleton.Animations()[0], hero->skeleton, 1),
               std::invalid_argument);
}

}  // namespace
