// Quantised keys (key_quantisation.h): what a compiled file's quantised tracks decode to, and the
// poses they give against the pipeline's float tracks. Every clip of every animated model in
// ../shared/assets (skipped when the folder is absent) and the generated hero is compiled once,
// written and read back; both clips are sampled at 30 Hz by the runtime's sampler, and every
// joint and skinned vertex must stay within 5e-5 of the model's size of the float result.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <vector>

#include "content_test_model.h"
#include "engine/animation/cpu_skinning.h"
#include "engine/animation/pose.h"
#include "engine/animation/track_sampler.h"
#include "engine/content/key_quantisation.h"
#include "engine/content/model_reader.h"
#include "support/synthetic_models.h"
#include "tools/pipeline/key_quantiser.h"
#include "tools/pipeline/key_reduction.h"
#include "tools/pipeline/model_writer.h"
#include "tools/pipeline/pipeline.h"

namespace {

constexpr float kPoseTolerance = 5e-5f;  // of the model's size

glm::vec4 Unit(glm::vec4 q) {
  return q / glm::length(q);
}

TEST(QuantisedKeys, RotationsDecodeWithinAQuantumOfTheirRange) {
  std::vector<glm::vec4> values;
  for (int k = 0; k < 50; ++k) {
    const float a = 0.07f * k;
    // Every component takes a turn as the largest, with both signs.
    values.push_back(Unit(glm::vec4(std::sin(a), -std::cos(1.3f * a), 0.3f * std::sin(2 * a),
                                    std::cos(a) * (k % 2 ? -1.0f : 1.0f))));
  }
  const pipeline::QuantisedTrack q = pipeline::QuantiseTrack(
      engine::TrackTarget::kRotation, engine::Interpolation::kLinear, values.data(), values.size());
  ASSERT_EQ(q.words.size(), values.size() * 3);
  ASSERT_EQ(q.ranges.size(), 2u);
  engine::AnimationTrack track;
  track.target = engine::TrackTarget::kRotation;
  float worst = 0.0f;
  for (size_t k = 0; k < values.size(); ++k) {
    const glm::vec4 d = engine::DecodeQuantisedValue(track, q.words.data(), q.ranges.data(), k);
    EXPECT_NEAR(glm::length(d), 1.0f, 1e-5f) << k;
    for (int c = 0; c < 4; ++c) worst = std::max(worst, std::fabs(d[c] - values[k][c]));
  }
  EXPECT_LE(worst, 1e-4f);
  EXPECT_EQ(worst, q.valueError);  // the error it reports is the error it has
}

TEST(QuantisedKeys, VectorWordsDecodeAsMinPlusQuantumTimesStep) {
  uint32_t state = 12345u;
  auto next = [&] { return state = state * 1664525u + 1013904223u; };
  for (int round = 0; round < 2000; ++round) {
    uint16_t words[3];
    glm::vec4 range[2];
    for (uint16_t& word : words) word = uint16_t(next() >> 16);
    for (int c = 0; c < 4; ++c) {
      range[0][c] = float(int(next() >> 20) - 2048) / 2048.0f;
      range[1][c] = float(next() >> 24) / (256.0f * 32767.0f);
    }
    // Translations and scales: min + q * step per component, w 0.
    const glm::vec4 vector = engine::DecodeWords(words, range, 3);
    const glm::vec4 expected(range[0].x + float(words[0]) * range[1].x,
                             range[0].y + float(words[1]) * range[1].y,
                             range[0].z + float(words[2]) * range[1].z, 0.0f);
    ASSERT_EQ(std::memcmp(&vector, &expected, sizeof(vector)), 0) << "round " << round;
  }
}

// Seven quantised rotation tracks (a full lane group and one of three), sampled on every path
// forward at 60 Hz, backwards, and after seeks: every value is the blend of the two keys decoded
// one at a time, to the bit.
TEST(QuantisedKeys, SamplerDecodesItsKeysExactly) {
  constexpr uint32_t kTracks = 7, kKeys = 40;
  engine::AnimationData clip;
  clip.duration = float(kKeys - 1) / 30.0f;
  for (uint32_t k = 0; k < kKeys; ++k) clip.keyTimes.push_back(float(k) / 30.0f);
  for (uint32_t t = 0; t < kTracks; ++t) {
    std::vector<glm::vec4> values;
    for (uint32_t k = 0; k < kKeys; ++k) {
      const float a = 0.05f * float(k) + 0.9f * float(t);
      values.push_back(Unit(glm::vec4(std::sin(a), std::cos(1.7f * a), 0.4f * float(t) - 1.0f,
                                      std::cos(a + float(t)))));
    }
    const pipeline::QuantisedTrack q = pipeline::QuantiseTrack(
        engine::TrackTarget::kRotation, engine::Interpolation::kLinear, values.data(), kKeys);
    engine::AnimationTrack track;
    track.bone = t;
    track.target = engine::TrackTarget::kRotation;
    track.encoding = engine::KeyEncoding::kQuantised;
    track.keyCount = kKeys;
    track.firstValue = uint32_t(clip.keyWords.size());
    track.firstRange = uint32_t(clip.keyRanges.size());
    clip.keyWords.insert(clip.keyWords.end(), q.words.begin(), q.words.end());
    clip.keyRanges.insert(clip.keyRanges.end(), q.ranges.begin(), q.ranges.end());
    clip.tracks.push_back(track);
  }
  ASSERT_EQ(engine::TrackSampler::DecodedSlots(clip), size_t(kTracks));
  std::vector<float> times;
  for (int s = 0; s <= 90; ++s) times.push_back(s / 60.0f);
  for (int s = 90; s >= 0; s -= 5) times.push_back(s / 60.0f);
  for (float time : {1.0f, 0.2f, 0.7f, 0.71f, 0.72f, 5.0f, 0.0f}) times.push_back(time);
  using Path = engine::TrackSampler::Path;
  for (Path path : {Path::kScalar, Path::kSse2, Path::kAvx2}) {
    if (!engine::TrackSampler::PathAvailable(path)) continue;
    engine::TrackSampler sampler;
    sampler.Bind(&clip);
    sampler.SetPath(path);
    for (float time : times) {
      std::vector<engine::BoneTransform> pose(kTracks);
      sampler.Sample(time, pose.data(), kTracks);
      const uint32_t key = engine::FindKey(clip.keyTimes.data(), kKeys, time, 0);
      for (const engine::AnimationTrack& track : clip.tracks) {
        const uint16_t* words = clip.Words(track);
        const glm::vec4* ranges = clip.Ranges(track);
        const glm::vec4 a = engine::DecodeRotation(words + key * 3, ranges);
        glm::vec4 expected = a;
        if (key + 1 < kKeys && time > clip.keyTimes[key]) {
          const glm::vec4 b = engine::DecodeRotation(words + (key + 1) * 3, ranges);
          const float t =
              (time - clip.keyTimes[key]) / (clip.keyTimes[key + 1] - clip.keyTimes[key]);
          expected = engine::BlendRotation(a, b, t);
        }
        const glm::vec4& got = pose[track.bone].rotation;
        ASSERT_EQ(std::memcmp(&got, &expected, sizeof(got)), 0)
            << "track " << track.bone << " at " << time << ": " << got.x << " " << got.y << " "
            << got.z << " " << got.w << " against " << expected.x << " " << expected.y << " "
            << expected.z << " " << expected.w << " on path " << int(path);
      }
    }
  }
}

TEST(QuantisedKeys, CubicTracksKeepTheirTangentsInTheirOwnRange) {
  std::vector<glm::vec4> values;  // in-tangent, value, out-tangent per key
  for (int k = 0; k < 20; ++k) {
    values.emplace_back(40.0f * std::sin(0.3f * k), -25.0f, 3.0f, 0.0f);
    values.emplace_back(0.01f * k, 2.0f + 0.001f * k, -1.0f, 0.0f);
    values.emplace_back(-40.0f * std::cos(0.3f * k), 25.0f, 3.0f, 0.0f);
  }
  const pipeline::QuantisedTrack q = pipeline::QuantiseTrack(
      engine::TrackTarget::kTranslation, engine::Interpolation::kCubicSpline, values.data(), 20);
  ASSERT_EQ(q.words.size(), 20u * 9);
  ASSERT_EQ(q.ranges.size(), 4u);
  EXPECT_LE(q.valueError, 0.2f / 65535);  // the values' own range, not the tangents'
  EXPECT_LE(q.tangentError, 80.0f / 65535);
  engine::AnimationTrack track;
  track.interpolation = engine::Interpolation::kCubicSpline;
  for (size_t v = 0; v < values.size(); ++v) {
    const glm::vec4 d = engine::DecodeQuantisedValue(track, q.words.data(), q.ranges.data(), v);
    EXPECT_NEAR(d.x, values[v].x, 1e-3f) << v;
    EXPECT_NEAR(d.y, values[v].y, 1e-3f) << v;
  }
}

TEST(QuantisedKeys, ValuesThatAreNotFiniteAreReportedAsUnquantisable) {
  std::vector<glm::vec4> values = {glm::vec4(1.0f), glm::vec4(NAN, 0, 0, 0)};
  const pipeline::QuantisedTrack q = pipeline::QuantiseTrack(
      engine::TrackTarget::kScale, engine::Interpolation::kLinear, values.data(), values.size());
  EXPECT_FALSE(q.valueError <= 1.0f);
}

// The sampler's quantised paths against the same clip in floats: a Linear rotation (decoded keys
// kept per track, played forward, then seeking back) and a CubicSpline translation (decoded from
// the clip each sample), at 30 Hz and again backwards.
TEST(QuantisedKeys, SamplerFollowsTheFloatTracksOnEveryPath) {
  const engine::ModelData floats = content_test::MakeKeyedSampleModel();
  const std::vector<uint8_t> bytes = pipeline::WriteModel(floats);
  const engine::ModelData quantised = engine::ReadModel(bytes.data(), bytes.size(), "keyed.model");
  const engine::AnimationData& a = floats.skeleton.Animations()[0];
  const engine::AnimationData& b = quantised.skeleton.Animations()[0];
  ASSERT_EQ(b.tracks.size(), 2u);
  ASSERT_TRUE(b.tracks[0].Quantised() && b.tracks[1].Quantised());
  ASSERT_EQ(b.tracks[1].interpolation, engine::Interpolation::kCubicSpline);
  const size_t bones = floats.skeleton.BoneCount();
  engine::TrackSampler sa, sb;
  sa.Bind(&a);
  sb.Bind(&b);
  std::vector<float> times;
  for (int s = 0; s <= 330; ++s) times.push_back(s / 30.0f);
  for (int s = 330; s >= 0; s -= 7) times.push_back(s / 30.0f);
  float worstRotation = 0.0f, worstTranslation = 0.0f;
  for (float time : times) {
    std::vector<engine::BoneTransform> pa = engine::ToVector(floats.skeleton.BonesBindPose()),
                                       pb(pa);
    sa.Sample(time, pa.data(), bones);
    sb.Sample(time, pb.data(), bones);
    worstRotation = std::max(worstRotation, glm::length(pa[1].rotation - pb[1].rotation));
    worstTranslation =
        std::max(worstTranslation, glm::length(pa[2].translation - pb[2].translation));
  }
  std::printf("worst rotation difference %.3g, translation %.3g\n", worstRotation,
              worstTranslation);
  EXPECT_LE(worstRotation, 1e-5f);
  EXPECT_LE(worstTranslation, 5e-5f);
  EXPECT_GT(worstRotation + worstTranslation, 0.0f);  // else nothing was quantised
}

// Joint origins and skinned vertices of the clip at `time`.
struct Posed {
  std::vector<glm::vec3> joints, vertices;
};
void Pose(const engine::ModelData& model, engine::TrackSampler& sampler, float time, Posed& out) {
  const engine::AnimatedModelData& skeleton = model.skeleton;
  const size_t bones = skeleton.BoneCount();
  std::vector<engine::BoneTransform> pose = engine::ToVector(skeleton.BonesBindPose());
  sampler.Sample(time, pose.data(), bones);
  std::vector<glm::mat4> absolute;
  const std::vector<glm::mat4> palette = testing_support::PaletteFor(model, pose, &absolute);
  out.joints.resize(bones);
  for (size_t b = 0; b < bones; ++b) out.joints[b] = glm::vec3(absolute[b][3]);
  out.vertices.resize(model.vertices.size());
  engine::SkinVertices(model.vertices.data(), model.vertices.size(), palette.data(), bones,
                       out.vertices.data(), nullptr);
}

// The largest distance, over every clip at 30 Hz, between the float and the quantised poses, as a
// fraction of the model's size; also how many tracks the file quantised.
struct Comparison {
  float worst = 0.0f;
  size_t quantised = 0, tracks = 0;
};
Comparison CompareClips(const engine::ModelData& floats, const engine::ModelData& quantised) {
  Comparison result;
  const float size = pipeline::ModelSize(floats);
  EXPECT_EQ(floats.skeleton.Animations().size(), quantised.skeleton.Animations().size());
  for (size_t c = 0; c < floats.skeleton.Animations().size(); ++c) {
    const engine::AnimationData& a = floats.skeleton.Animations()[c];
    const engine::AnimationData& b = quantised.skeleton.Animations()[c];
    for (const engine::AnimationTrack& track : b.tracks) result.quantised += track.Quantised();
    result.tracks += b.tracks.size();
    engine::TrackSampler sa, sb;
    sa.Bind(&a);
    sb.Bind(&b);
    Posed pa, pb;
    const int samples = int(std::floor(a.duration * 30.0f));
    for (int s = 0; s <= samples; ++s) {
      const float time = s / 30.0f;
      Pose(floats, sa, time, pa);
      Pose(quantised, sb, time, pb);
      for (size_t j = 0; j < pa.joints.size(); ++j)
        result.worst = std::max(result.worst, glm::length(pa.joints[j] - pb.joints[j]) / size);
      for (size_t v = 0; v < pa.vertices.size(); ++v)
        result.worst = std::max(result.worst, glm::length(pa.vertices[v] - pb.vertices[v]) / size);
    }
  }
  return result;
}

// Returns how many tracks were quantised.
size_t ExpectPosesKept(const std::filesystem::path& source, const char* label) {
  const engine::ModelData floats = pipeline::CompileModel(source.string());
  const std::vector<uint8_t> bytes = pipeline::WriteModel(floats);
  const engine::ModelData quantised = engine::ReadModel(bytes.data(), bytes.size(), label);
  const Comparison c = CompareClips(floats, quantised);
  std::printf("%s: %zu of %zu tracks quantised, worst pose error %.3g of the model's size\n", label,
              c.quantised, c.tracks, c.worst);
  EXPECT_LE(c.worst, kPoseTolerance) << label;
  return c.quantised;
}

TEST(QuantisedKeys, SharedAssetPosesStayWithinTheirBudget) {
  const std::filesystem::path assets(WALKER_SHARED_ASSETS);
  if (!std::filesystem::is_directory(assets)) {
    GTEST_SKIP() << "shared test assets not found at " << assets;
  }
  size_t quantised = 0;
  for (const char* name : {"robot", "girl", "greenman", "rigged_figure"}) {
    const std::filesystem::path source = assets / (std::string(name) + ".glb");
    if (!std::filesystem::exists(source)) {
      ADD_FAILURE() << source << " is missing from the shared assets";
      continue;
    }
    quantised += ExpectPosesKept(source, name);
  }
  EXPECT_GT(quantised, 100u);  // else the comparison measured floats against floats
}

TEST(QuantisedKeys, HeroPosesStayWithinTheirBudget) {
  const std::filesystem::path hero = std::filesystem::path(WALKER_CONTENT_DIR) / "src" / "hero.glb";
  if (!std::filesystem::exists(hero)) {
    GTEST_SKIP() << "the generated hero is not at " << hero;
  }
  EXPECT_GT(ExpectPosesKept(hero, "hero"), 0u);
}

}  // namespace
