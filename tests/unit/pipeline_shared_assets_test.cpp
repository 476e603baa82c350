// Every real-world model in ../shared/assets compiles, writes, and loads back through the
// ContentManager, with the joint counts and clip names its README lists, and with counts that
// agree with what tinygltf reads from the same file. Skips when the folder is absent.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "content_test_model.h"
#include "engine/animation/cpu_skinning.h"
#include "engine/animation/pose.h"
#include "engine/animation/track_sampler.h"
#include "engine/content/content_manager.h"
#include "engine/content/keyframe_list.h"
#include "engine/content/model_reader.h"
#include "engine/content/track_evaluator.h"
#include "engine/content/vertex_quantization.h"
#include "tools/pipeline/gltf_importer.h"
#include "tools/pipeline/model_writer.h"
#include "tools/pipeline/pipeline.h"

namespace {

struct AssetFacts {
  const char* file;
  size_t joints;
  std::vector<std::string> clips;
  size_t vertices;
  size_t primitives;
  size_t images;
};

// From ../shared/assets/README.md. rigged_figure's one clip is unnamed, so it gets "clip0".
const std::vector<AssetFacts>& Facts() {
  static const std::vector<AssetFacts> facts = {
      {"girl", 23, {"IdleTrack", "RunTrack"}, 496, 2, 1},
      {"greenman", 12, {"0_pose", "1_idle", "2_move", "3_attack"}, 196, 1, 1},
      {"greenman_hat", 0, {}, 49, 1, 1},
      {"greenman_shield", 0, {}, 64, 1, 1},
      {"greenman_sword", 0, {}, 88, 1, 1},
      {"rigged_figure", 19, {"clip0"}, 370, 1, 0},
      {"robot",
       43,
       {"Robot_Dance", "Robot_Death", "Robot_Idle", "Robot_Jump", "Robot_No", "Robot_Punch",
        "Robot_Running", "Robot_Sitting", "Robot_Standing", "Robot_ThumbsUp", "Robot_Walking",
        "Robot_WalkJump", "Robot_Wave", "Robot_Yes"},
       7218,
       19,
       0},
  };
  return facts;
}

// Compiles without key reduction, for the tests that compare the compiled keys with the source's
// (key_reduction_test.cpp checks the reduced poses).
pipeline::CompileOptions EveryKey() {
  pipeline::CompileOptions options;
  options.keyTolerance = 0.0f;
  return options;
}

std::string AssetPath(const std::string& name) {
  return std::string(WALKER_SHARED_ASSETS) + "/" + name + ".glb";
}

class SharedAssets : public ::testing::TestWithParam<AssetFacts> {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(AssetPath(GetParam().file))) {
      GTEST_SKIP() << "shared test models not found at " << WALKER_SHARED_ASSETS
                   << " (a fresh clone has none)";
    }
  }
};

TEST_P(SharedAssets, CompilesAndLoadsWithTheListedContents) {
  const AssetFacts& facts = GetParam();
  content_test::TempDir dir;
  std::vector<std::string> warnings;
  pipeline::BuildModelFile(AssetPath(facts.file), dir / (std::string(facts.file) + ".model"),
                           &warnings);
  engine::ContentManager content(dir.Path().string());
  std::shared_ptr<const engine::ModelData> model = content.Load<engine::ModelData>(facts.file);
  const engine::AnimatedModelData& s = model->skeleton;

  size_t joints = 0;
  for (uint8_t j : s.BonesIsJoint()) joints += j;
  EXPECT_EQ(joints, facts.joints);
  std::vector<std::string> clips;
  for (const engine::AnimationData& clip : s.Animations()) clips.push_back(clip.name);
  EXPECT_EQ(clips, facts.clips);
  EXPECT_EQ(model->vertices.size(), facts.vertices);
  EXPECT_EQ(model->parts.size(), facts.primitives);
  EXPECT_EQ(model->textures.size(), facts.images);
  for (const engine::TextureData& t : model->textures)
    EXPECT_EQ(t.rgba.size(), size_t(t.width) * t.height * 4);
  for (const engine::AnimationData& clip : s.Animations()) {
    EXPECT_GT(clip.duration, 0.0f) << clip.name;
    EXPECT_FALSE(clip.tracks.empty()) << clip.name;
    EXPECT_FALSE(clip.keyframes.empty()) << clip.name;
  }
  EXPECT_LE(model->boundsMin.x, model->boundsMax.x);
  EXPECT_LT(model->boundsMin.y, model->boundsMax.y);
  for (const engine::SkinnedVertex& v : model->vertices) {
    EXPECT_NEAR(v.weights.x + v.weights.y + v.weights.z + v.weights.w, 1.0f, 1e-5f);
  }
}

TEST_P(SharedAssets, CountsAgreeWithTinyGltf) {
  const AssetFacts& facts = GetParam();
  tinygltf::TinyGLTF loader;
  tinygltf::Model gltf;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&gltf, &err, &warn, AssetPath(facts.file))) << err;
  engine::ModelData model = pipeline::CompileModel(AssetPath(facts.file), nullptr, EveryKey());
  size_t indices = 0, keys = 0, channels = 0;
  for (const tinygltf::Mesh& mesh : gltf.meshes) {
    for (const tinygltf::Primitive& p : mesh.primitives)
      indices += gltf.accessors[size_t(p.indices)].count;
  }
  // A channel whose values never change is compiled to one key (all these are LINEAR or STEP).
  const pipeline::RawScene raw = pipeline::ImportGltf(AssetPath(facts.file));
  for (const pipeline::RawClip& clip : raw.clips) {
    for (const pipeline::RawChannel& c : clip.channels) {
      bool constant = true;
      for (const glm::vec4& v : c.values) constant = constant && v == c.values[0];
      keys += constant ? 1 : c.times.size();
      ++channels;
    }
  }
  size_t trackKeys = 0, tracks = 0;
  for (const engine::AnimationData& clip : model.skeleton.Animations()) {
    tracks += clip.tracks.size();
    for (const engine::AnimationTrack& t : clip.tracks) trackKeys += t.KeyCount();
  }
  // Each mesh node is used once in these files, so the index totals match exactly.
  EXPECT_EQ(model.indices.size(), indices);
  EXPECT_EQ(tracks, channels);
  EXPECT_EQ(trackKeys, keys);
  EXPECT_EQ(model.materials.size(), gltf.materials.empty() ? 1u : gltf.materials.size());
  size_t skinJoints = gltf.skins.empty() ? 0 : gltf.skins[0].joints.size();
  EXPECT_EQ(skinJoints, facts.joints);
}

// Textures are stored as the source's own image files (no re-encoding, no raw pixels) and load
// back to exactly the pixels tinygltf decodes from the .glb.
TEST_P(SharedAssets, TexturesKeepTheSourceImageFiles) {
  const AssetFacts& facts = GetParam();
  tinygltf::TinyGLTF loader;
  tinygltf::Model gltf;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&gltf, &err, &warn, AssetPath(facts.file))) << err;
  content_test::TempDir dir;
  pipeline::BuildModelFile(AssetPath(facts.file), dir / "m.model");
  const engine::ModelData model = engine::ReadModelFile(dir / "m.model");
  ASSERT_EQ(model.textures.size(), gltf.images.size());
  for (size_t i = 0; i < gltf.images.size(); ++i) {
    const tinygltf::Image& image = gltf.images[i];
    const tinygltf::BufferView& view = gltf.bufferViews[size_t(image.bufferView)];
    const uint8_t* source = gltf.buffers[size_t(view.buffer)].data.data() + view.byteOffset;
    const engine::TextureData& t = model.textures[i];
    EXPECT_EQ(t.encoded, std::vector<uint8_t>(source, source + view.byteLength)) << t.name;
    ASSERT_EQ(image.component, 4);
    EXPECT_EQ(t.width, uint32_t(image.width));
    EXPECT_EQ(t.height, uint32_t(image.height));
    EXPECT_TRUE(t.rgba == image.image) << t.name << ": decoded pixels differ from tinygltf's";
  }
}

// The file stores no keyframe list: the reader derives it from the tracks, and gets exactly the
// list the compiler built.
TEST_P(SharedAssets, KeyframesDerivedAtLoadMatchTheCompiledOnes) {
  const AssetFacts& facts = GetParam();
  content_test::TempDir dir;
  const engine::ModelData compiled = pipeline::CompileModel(AssetPath(facts.file));
  pipeline::BuildModelFile(AssetPath(facts.file), dir / "m.model");
  const engine::ModelData loaded = engine::ReadModelFile(dir / "m.model");
  ASSERT_EQ(loaded.skeleton.Animations().size(), compiled.skeleton.Animations().size());
  for (size_t c = 0; c < compiled.skeleton.Animations().size(); ++c) {
    const std::vector<engine::Keyframe>& a = compiled.skeleton.Animations()[c].keyframes;
    const std::vector<engine::Keyframe>& b = loaded.skeleton.Animations()[c].keyframes;
    ASSERT_EQ(a.size(), b.size());
    ASSERT_FALSE(b.empty());
    for (size_t k = 0; k < a.size(); ++k) {
      ASSERT_EQ(a[k].time, b[k].time) << k;
      ASSERT_EQ(a[k].bone, b[k].bone) << k;
      ASSERT_TRUE(content_test::NearTransform(a[k].transform, b[k].transform)) << k;
    }
  }
}

// The derived list is what the chapter's keyframes mean, checked from their definition rather than
// against the derivation: one keyframe per animated bone per distinct key time of that bone's
// tracks, sorted by time (bones in track order at equal times), each animated channel exactly
// SampleTrack's value at that time and every other channel the bind pose's.
TEST_P(SharedAssets, DerivedKeyframesAreEachBonesChannelsAtItsKeyTimes) {
  const engine::ModelData model = pipeline::CompileModel(AssetPath(GetParam().file));
  const engine::AnimatedModelData& s = model.skeleton;
  for (const engine::AnimationData& clip : s.Animations()) {
    std::vector<uint32_t> boneOrder;
    std::map<uint32_t, std::set<float>> timesOf;
    for (const engine::AnimationTrack& track : clip.tracks) {
      if (boneOrder.empty() || boneOrder.back() != track.bone) boneOrder.push_back(track.bone);
      const float* times = clip.Times(track);
      timesOf[track.bone].insert(times, times + track.keyCount);
    }
    size_t expected = 0;
    for (const auto& [bone, times] : timesOf) expected += times.size();
    ASSERT_EQ(clip.keyframes.size(), expected) << clip.name;
    std::map<uint32_t, std::set<float>> seen;
    for (size_t k = 0; k < clip.keyframes.size(); ++k) {
      const engine::Keyframe& key = clip.keyframes[k];
      if (k > 0) {
        const engine::Keyframe& before = clip.keyframes[k - 1];
        ASSERT_LE(before.time, key.time) << clip.name << " " << k;
        if (before.time == key.time) {
          const auto rank = [&](uint32_t bone) {
            return std::find(boneOrder.begin(), boneOrder.end(), bone) - boneOrder.begin();
          };
          ASSERT_LT(rank(before.bone), rank(key.bone)) << clip.name << " " << k;
        }
      }
      ASSERT_TRUE(timesOf[key.bone].count(key.time)) << clip.name << " " << k;
      ASSERT_TRUE(seen[key.bone].insert(key.time).second) << clip.name << " twice at " << k;
      engine::BoneTransform want = s.BonesBindPose()[key.bone];
      for (const engine::AnimationTrack& track : clip.tracks) {
        if (track.bone != key.bone) continue;
        const glm::vec4 v = engine::SampleTrack(clip, track, key.time);
        if (track.target == engine::TrackTarget::kTranslation) want.translation = glm::vec3(v);
        if (track.target == engine::TrackTarget::kRotation) want.rotation = v;
        if (track.target == engine::TrackTarget::kScale) want.scale = glm::vec3(v);
      }
      ASSERT_TRUE(content_test::SameTransform(want, key.transform)) << clip.name << " " << k;
    }
  }
}

// Every compiled track, constant ones collapsed to one key included, gives the source channel's
// value at 30 samples per second over its clip (to float rounding: the compiled clip's pooled key
// times interpolate a last bit differently).
TEST_P(SharedAssets, CompiledTracksPoseAsTheSourceChannels) {
  const AssetFacts& facts = GetParam();
  const pipeline::RawScene raw = pipeline::ImportGltf(AssetPath(facts.file));
  const engine::ModelData model =
      pipeline::CompileModel(AssetPath(facts.file), nullptr, EveryKey());
  const engine::AnimatedModelData& s = model.skeleton;
  ASSERT_EQ(raw.clips.size(), s.Animations().size());
  size_t collapsed = 0, compared = 0;
  for (size_t c = 0; c < raw.clips.size(); ++c) {
    const engine::AnimationData& clip = s.Animations()[c];
    for (const pipeline::RawChannel& channel : raw.clips[c].channels) {
      const std::string& node = raw.nodes[size_t(channel.node)].name;
      const auto named = std::find(s.BoneNames().begin(), s.BoneNames().end(), node);
      ASSERT_NE(named, s.BoneNames().end()) << node;
      const uint32_t bone = uint32_t(named - s.BoneNames().begin());
      const engine::AnimationTrack* track = nullptr;
      for (const engine::AnimationTrack& t : clip.tracks)
        if (t.bone == bone && t.target == channel.target) track = &t;
      ASSERT_NE(track, nullptr) << node;
      engine::AnimationData source;
      const engine::AnimationTrack& original = engine::AddTrack(
          source, bone, channel.target, channel.interpolation, channel.times, channel.values);
      if (track->KeyCount() < original.KeyCount()) ++collapsed;
      for (int i = 0; i <= int(clip.duration * 30.0f) + 1; ++i) {
        const float time = float(i) / 30.0f;
        const glm::vec4 want = engine::SampleTrack(source, original, time);
        const glm::vec4 got = engine::SampleTrack(clip, *track, time);
        for (int k = 0; k < 4; ++k) {
          ASSERT_NEAR(got[k], want[k], 1e-6f * (1.0f + std::abs(want[k])))
              << clip.name << " " << node << " at " << time;
        }
        ++compared;
      }
    }
  }
  if (!facts.clips.empty()) {
    EXPECT_GT(compared, 0u);
  }
  if (std::string(facts.file) == "robot") {
    EXPECT_EQ(collapsed, 431u);
  }
}

// Each part's vertices are numbered in the order its triangles first use them (any vertex no
// triangle uses comes after), and the renumbering moved whole vertices: the triangles, in order,
// are those of the same compile in the source's vertex order, vertex for vertex.
TEST_P(SharedAssets, PartsAreInVertexFetchOrder) {
  const AssetFacts& facts = GetParam();
  pipeline::CompileOptions sourceOrder;
  sourceOrder.vertexOrder = pipeline::VertexOrder::kSource;
  const engine::ModelData before =
      pipeline::CompileModel(AssetPath(facts.file), nullptr, sourceOrder);
  const engine::ModelData after = pipeline::CompileModel(AssetPath(facts.file));
  ASSERT_EQ(after.parts.size(), before.parts.size());
  ASSERT_EQ(after.indices.size(), before.indices.size());
  ASSERT_EQ(after.vertices.size(), before.vertices.size());
  auto same = [](const engine::SkinnedVertex& a, const engine::SkinnedVertex& b) {
    return a.position == b.position && a.normal == b.normal && a.uv == b.uv &&
           std::equal(a.joints, a.joints + 4, b.joints) && a.weights == b.weights;
  };
  size_t renumbered = 0;
  for (size_t p = 0; p < after.parts.size(); ++p) {
    const engine::MeshPart& part = after.parts[p];
    const engine::MeshPart& old = before.parts[p];
    ASSERT_EQ(part.firstIndex, old.firstIndex);
    ASSERT_EQ(part.indexCount, old.indexCount);
    ASSERT_EQ(part.firstVertex, old.firstVertex);
    ASSERT_EQ(part.vertexCount, old.vertexCount);
    uint32_t used = 0;
    for (uint32_t i = part.firstIndex; i < part.firstIndex + part.indexCount; ++i) {
      const uint32_t index = after.indices[i];
      ASSERT_LE(index, used) << "part " << p << " index " << i << " skips ahead";
      if (index == used) ++used;
      const uint32_t oldIndex = before.indices[i];
      renumbered += index != oldIndex;
      ASSERT_TRUE(same(after.vertices[part.firstVertex + index],
                       before.vertices[old.firstVertex + oldIndex]))
          << "part " << p << " index " << i;
    }
    ASSERT_LE(used, part.vertexCount);
    // The unused vertices are the same ones, in the source's relative order.
    std::vector<bool> referenced(old.vertexCount, false);
    for (uint32_t i = old.firstIndex; i < old.firstIndex + old.indexCount; ++i)
      referenced[before.indices[i]] = true;
    uint32_t next = used;
    for (uint32_t v = 0; v < old.vertexCount; ++v) {
      if (referenced[v]) continue;
      ASSERT_LT(next, part.vertexCount);
      EXPECT_TRUE(
          same(after.vertices[part.firstVertex + next++], before.vertices[old.firstVertex + v]));
    }
    EXPECT_EQ(next, part.vertexCount) << "part " << p;
  }
  std::printf("%s: %zu of %zu indices renumbered\n", facts.file, renumbered, after.indices.size());
}

// The quantised mesh of every shared asset and of the generated hero against the processor's
// float output: each vertex attribute within its bound, and the skinned positions of every clip at
// 30 Hz within 2e-5 of the model's size (the rest of the pose budget of 5e-5 is the clip keys').
// Prints the worst figures it measured.
class QuantisedMesh : public ::testing::TestWithParam<std::string> {
 protected:
  std::string Path() const {
    return GetParam() == "hero" ? std::string(WALKER_CONTENT_DIR) + "/src/hero.glb"
                                : AssetPath(GetParam());
  }
  void SetUp() override {
    if (!std::filesystem::exists(Path())) {
      GTEST_SKIP() << Path() << " not found (shared test models are absent from a fresh clone; "
                   << "the hero is generated by the build)";
    }
  }
};

// Every clip's pose at 30 Hz (the bind pose when there is none) as skinning palettes.
std::vector<std::vector<glm::mat4>> PalettesAt30Hz(const engine::AnimatedModelData& s) {
  std::vector<std::vector<glm::mat4>> palettes;
  auto add = [&](const engine::AnimationData* clip, float time) {
    std::vector<engine::BoneTransform> pose = engine::ToVector(s.BonesBindPose());
    if (clip) {
      engine::TrackSampler sampler;
      sampler.Bind(clip);
      sampler.Sample(time, pose.data(), pose.size());
    }
    std::vector<glm::mat4> local(pose.size()), absolute(pose.size()), palette(pose.size());
    engine::PoseToMatrices(pose.data(), nullptr, pose.size(), local.data());
    engine::LocalToAbsolute(s.BonesParent().data(), local.data(), pose.size(), glm::mat4(1.0f),
                            absolute.data());
    engine::ComputePalette(absolute.data(), s.BonesInverseBindPose().data(), pose.size(),
                           palette.data());
    palettes.push_back(std::move(palette));
  };
  add(nullptr, 0.0f);
  for (const engine::AnimationData& clip : s.Animations()) {
    for (int i = 0; i <= int(clip.duration * 30.0f); ++i) add(&clip, float(i) / 30.0f);
  }
  return palettes;
}

TEST_P(QuantisedMesh, VerticesAndSkinnedPosesStayWithinTheBudget) {
  const engine::ModelData model = pipeline::CompileModel(Path());
  const std::vector<uint8_t> bytes = pipeline::WriteModel(model);
  const engine::ModelData back = engine::ReadModel(bytes.data(), bytes.size(), GetParam());
  ASSERT_EQ(back.vertices.size(), model.vertices.size());
  content_test::ExpectSameTriangles(model.indices, back.indices);
  // meshoptimizer's codecs (off by default) are lossless over the quantised streams.
  pipeline::WriteOptions codecs;
  codecs.meshCodecs = {true, true};
  const std::vector<uint8_t> compressed = pipeline::WriteModel(model, codecs);
  EXPECT_LT(compressed.size(), bytes.size());
  const engine::ModelData expanded =
      engine::ReadModel(compressed.data(), compressed.size(), GetParam());
  ASSERT_EQ(expanded.vertices.size(), back.vertices.size());
  EXPECT_EQ(0, std::memcmp(expanded.vertices.data(), back.vertices.data(),
                           back.vertices.size() * sizeof(engine::SkinnedVertex)));
  content_test::ExpectSameTriangles(back.indices, expanded.indices);
  const glm::vec3 extent = model.boundsMax - model.boundsMin;
  const float size = std::max({extent.x, extent.y, extent.z});
  ASSERT_GT(size, 0.0f);
  const float budget = 2e-5f * size;

  // The UV error is measured in texels of the largest texture at the largest tile.
  float texels = 0.0f, tile = 1.0f;
  for (const auto& t : model.textures) texels = std::max({texels, float(t.width), float(t.height)});
  for (const auto& m : model.materials) tile = std::max({tile, m.uvTile.x, m.uvTile.y});
  float position = 0.0f, angle = 0.0f, uv = 0.0f, weight = 0.0f, sum = 0.0f;
  for (size_t i = 0; i < model.vertices.size(); ++i) {
    const engine::SkinnedVertex &a = model.vertices[i], &b = back.vertices[i];
    position = std::max(position, glm::length(a.position - b.position));
    angle = std::max(angle, content_test::NormalAngle(a.normal, b.normal));
    uv = std::max({uv, std::abs(a.uv.x - b.uv.x), std::abs(a.uv.y - b.uv.y)});
    for (int c = 0; c < 4; ++c) {
      EXPECT_EQ(a.joints[c], b.joints[c]) << i;
      weight = std::max(weight, std::abs(a.weights[c] - b.weights[c]));
    }
    sum = std::max(sum, std::abs(b.weights.x + b.weights.y + b.weights.z + b.weights.w - 1.0f));
  }
  EXPECT_LE(position, budget);
  EXPECT_LE(angle, content_test::kNormalAngleBound);
  EXPECT_LE(uv * texels * tile, engine::vertex_quantization::kMaxUvErrorTexels);
  EXPECT_LE(weight, content_test::kWeightBound + 1e-6f);  // + the source's own sum's rounding
  EXPECT_LE(sum, 1e-6f);

  float skinned = 0.0f;
  const std::vector<std::vector<glm::mat4>> palettes = PalettesAt30Hz(model.skeleton);
  std::vector<glm::vec3> want(model.vertices.size()), got(model.vertices.size());
  for (const std::vector<glm::mat4>& palette : palettes) {
    engine::SkinVertices(model.vertices.data(), model.vertices.size(), palette.data(),
                         palette.size(), want.data(), nullptr);
    engine::SkinVertices(back.vertices.data(), back.vertices.size(), palette.data(), palette.size(),
                         got.data(), nullptr);
    for (size_t i = 0; i < want.size(); ++i)
      skinned = std::max(skinned, glm::length(want[i] - got[i]));
  }
  EXPECT_LE(skinned, budget);
  std::printf(
      "%s: %zu vertices, %zu poses; worst position error %.2e of the model's size, skinned "
      "%.2e; normal %.4f degrees; uv %.2e (%.4f texels of %g at tile %g); weight %.2e, sum %.1e\n",
      GetParam().c_str(), model.vertices.size(), palettes.size(), position / size, skinned / size,
      angle * 57.29578f, uv, uv * texels * tile, texels, tile, weight, sum);
}

INSTANTIATE_TEST_SUITE_P(Models, QuantisedMesh,
                         ::testing::Values("girl", "greenman", "greenman_hat", "greenman_shield",
                                           "greenman_sword", "rigged_figure", "robot", "hero"));

INSTANTIATE_TEST_SUITE_P(Models, SharedAssets, ::testing::ValuesIn(Facts()),
                         [](const auto& info) { return std::string(info.param.file); });

}  // namespace
