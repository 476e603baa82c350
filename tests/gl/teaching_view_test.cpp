// The teaching view's panel groups bones that share key times into one row: the hero keys every
// bone of its walk at the same times (one row for all 23 bones), while a clip whose bones are keyed
// at different times gets one row per set of times, and bones a clip leaves alone are in none.

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "engine/animation/animated_model.h"
#include "engine/animation/key_thinning.h"
#include "engine/content/model_reader.h"
#include "game/teaching_view.h"
#include "support/synthetic_models.h"

namespace {

std::shared_ptr<engine::ModelData> LoadHero() {
  const std::filesystem::path path = std::filesystem::path(WALKER_CONTENT_DIR) / "hero.model";
  if (!std::filesystem::exists(path)) return nullptr;
  return std::make_shared<engine::ModelData>(engine::ReadModelFile(path.string()));
}

int ClipIndex(const engine::ModelData& model, const char* name) {
  for (size_t c = 0; c < model.skeleton.Animations().size(); ++c)
    if (model.skeleton.Animations()[c].name == name) return static_cast<int>(c);
  return -1;
}

TEST(TeachingViewPanel, BonesSharingKeyTimesShareARow) {
  std::shared_ptr<engine::ModelData> hero = LoadHero();
  if (!hero) GTEST_SKIP() << "build the content target first";
  const int walk = ClipIndex(*hero, "walk"), wave = ClipIndex(*hero, "wave");
  ASSERT_GE(walk, 0);
  ASSERT_GE(wave, 0);
  // Every walk track on the same 31 times (the compiler keeps a constant track as one held key,
  // which would be a key-time set of its own), and the wave's tracks on 4 other shared times.
  engine::RawAnimatedModel raw = hero->skeleton.ToRaw();
  raw.animations[walk] = engine::ThinKeys(raw.animations[walk], hero->skeleton, 31);
  raw.animations[wave] = engine::ThinKeys(raw.animations[wave], hero->skeleton, 4);
  hero->skeleton = engine::AnimatedModelData::Build(std::move(raw), "hero");
  engine::AnimatedModel character(nullptr);
  character.Load(hero);
  walker::TeachingView view;
  view.Load(hero);

  character.Play(walk);
  character.Seek(0.3f);
  view.Update(character);
  EXPECT_EQ(view.GroupCount(), 1);
  for (int b = 0; b < static_cast<int>(hero->skeleton.BoneCount()); ++b)
    EXPECT_EQ(view.Group(b), 0);

  character.Play(wave);
  view.Update(character);
  EXPECT_EQ(view.GroupCount(), 1);
  int animated = 0;
  for (int b = 0; b < static_cast<int>(hero->skeleton.BoneCount()); ++b)
    animated += view.Group(b) == 0;
  EXPECT_EQ(animated, 5);  // the wave moves five bones of the right arm and chest

  // Two sets of key times: half of the walk's tracks thinned to 3 keys, the rest at the 31.
  const engine::AnimationData& clip = hero->skeleton.Animations()[walk];
  const engine::AnimationData thin = engine::ThinKeys(clip, hero->skeleton, 3);
  engine::AnimationData mixed;
  mixed.name = "mixed";
  mixed.duration = clip.duration;
  for (size_t t = 0; t < clip.tracks.size(); ++t) {
    const engine::AnimationData& from = clip.tracks[t].bone % 2 ? thin : clip;
    const engine::AnimationTrack& track = from.tracks[t];
    engine::AddTrack(mixed, track.bone, track.target, track.interpolation,
                     std::vector<float>(from.Times(track), from.Times(track) + track.KeyCount()),
                     engine::TrackValues(from, track));
  }
  testing_support::AppendClips(*hero, {mixed});
  engine::AnimatedModel other(nullptr);
  other.Load(hero);
  walker::TeachingView view2;
  view2.Load(hero);
  other.Play(static_cast<int>(hero->skeleton.Animations().size()) - 1);
  other.Seek(0.4f);
  view2.Update(other);
  EXPECT_EQ(view2.GroupCount(), 2);
  EXPECT_NE(view2.Group(0), view2.Group(1));
  EXPECT_EQ(view2.Group(1), view2.Group(3));

  // A bone whose rotation is held (one key) but whose translation is keyed shows the keyed track,
  // so it joins the bones keyed at the same times instead of a row of its own.
  // (The push_back above may have moved the clips: look the walk up again.)
  const engine::AnimationData even =
      engine::ThinKeys(hero->skeleton.Animations()[walk], hero->skeleton, 3);
  engine::AnimationData held;
  held.name = "held";
  held.duration = even.duration;
  bool heldOne = false;
  for (const engine::AnimationTrack& track : even.tracks) {
    const bool hold = track.bone == 0 && track.target == engine::TrackTarget::kRotation;
    heldOne |= hold;
    const uint32_t keys = hold ? 1u : track.KeyCount();
    engine::AddTrack(held, track.bone, track.target, track.interpolation,
                     std::vector<float>(even.Times(track), even.Times(track) + keys),
                     std::vector<glm::vec4>(even.Values(track),
                                            even.Values(track) + keys * track.ValuesPerKey()));
  }
  ASSERT_TRUE(heldOne);
  testing_support::AppendClips(*hero, {held});
  engine::AnimatedModel third(nullptr);
  third.Load(hero);
  walker::TeachingView view3;
  view3.Load(hero);
  third.Play(static_cast<int>(hero->skeleton.Animations().size()) - 1);
  view3.Update(third);
  EXPECT_EQ(view3.GroupCount(), 1);
  EXPECT_EQ(view3.Group(0), view3.Group(1));
}

}  // namespace
