#pragma once
// Test helpers for the compiled content format: a small ModelData with every field set to a
// distinct value, a deep equality check, temporary folders, and byte-level helpers that find a
// section in a compiled file and recompute section checksums after a test has edited the bytes.

#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "engine/content/byte_reader.h"
#include "engine/content/content_format.h"
#include "engine/content/keyframe_list.h"
#include "engine/content/model_data.h"

namespace content_test {

// What quantising a vertex may change (vertex_quantization.h): the normal's angle in radians, and
// each weight (one 1/65535 code, plus float rounding).
constexpr float kNormalAngleBound = 2e-4f;  // 0.011 degrees
constexpr float kWeightBound = 1.0f / 65535.0f + 1e-7f;

inline engine::ModelData MakeSampleModel() {
  engine::ModelData m;
  engine::RawAnimatedModel s;
  s.boneNames = {"root", "spine", "arm"};
  s.bonesParent = {engine::kNoParent, 0, 1};
  s.bonesIsJoint = {0, 1, 1};
  for (int i = 0; i < 3; ++i) {
    engine::BoneTransform t;
    t.translation = glm::vec3(0.5f * i, 1.0f + i, -0.25f * i);
    t.rotation = glm::normalize(glm::vec4(0.1f * i, 0.2f, 0.0f, 1.0f));
    t.scale = glm::vec3(1.0f + 0.5f * i);
    s.bonesBindPose.push_back(t);
    glm::mat4 inv(1.0f);
    inv[3] = glm::vec4(-0.5f * i, -1.0f - i, 0.25f * i, 1.0f);
    inv[0][1] = 0.125f * i;
    s.bonesInverseBindPose.push_back(inv);
  }
  engine::AnimationData clip;
  clip.name = "wave";
  clip.duration = 2.0f;
  engine::AddTrack(clip, 1, engine::TrackTarget::kRotation, engine::Interpolation::kLinear,
                   {0.0f, 1.0f, 2.0f}, {{0, 0, 0, 1}, {0, 0.7071f, 0, 0.7071f}, {0, 1, 0, 0}});
  engine::AddTrack(
      clip, 2, engine::TrackTarget::kTranslation, engine::Interpolation::kCubicSpline, {0.0f, 2.0f},
      {{0, 0, 0, 0}, {1, 2, 3, 0}, {0.5f, 0, 0, 0}, {0, 0.5f, 0, 0}, {4, 5, 6, 0}, {0, 0, 0, 0}});
  engine::BuildKeyframes(clip, s.bonesBindPose);  // as the compiler and the reader derive them
  s.animations.push_back(clip);
  engine::AnimationData empty;
  empty.name = "still";
  s.animations.push_back(empty);
  m.skeleton = engine::AnimatedModelData::Build(std::move(s), "sample model");

  for (int v = 0; v < 5; ++v) {
    engine::SkinnedVertex vertex;
    vertex.position = glm::vec3(v, 2.0f * v, -1.0f);
    vertex.normal = glm::vec3(0.0f, 0.0f, 1.0f);
    vertex.uv = glm::vec2(0.25f * v, 1.0f - 0.25f * v);
    vertex.joints[0] = uint16_t(v % 3);
    vertex.joints[1] = 2;
    vertex.weights = glm::vec4(0.75f, 0.25f, 0.0f, 0.0f);
    m.vertices.push_back(vertex);
  }
  m.indices = {0, 1, 2, 0, 2, 1};
  m.parts = {{0, 3, 0, 3, 0}, {3, 3, 2, 3, 1}};
  m.meshes = {{"body", 0, 1}, {"hat", 1, 1}};
  engine::MaterialData plain;
  plain.name = "plain";
  plain.diffuseColor = glm::vec4(0.1f, 0.2f, 0.3f, 1.0f);
  engine::MaterialData textured;
  textured.name = "textured";
  textured.texture = 0;
  textured.specularPower = 8.0f;
  textured.uvTile = glm::vec2(2.0f, 3.0f);
  m.materials = {plain, textured};
  engine::TextureData texture;
  texture.name = "checker";
  texture.width = 2;
  texture.height = 1;
  texture.rgba = {255, 0, 0, 255, 0, 255, 0, 128};
  m.textures = {texture};
  m.boundsMin = glm::vec3(0.0f, 0.0f, -1.0f);
  m.boundsMax = glm::vec3(4.0f, 8.0f, -1.0f);
  return m;
}

inline bool SameTransform(const engine::BoneTransform& a, const engine::BoneTransform& b) {
  return a.translation == b.translation && a.rotation == b.rotation && a.scale == b.scale;
}

// True when the two transforms differ by no more than a quantised key's error (key_quantisation.h)
// per component, relative to the component's size.
inline bool NearTransform(const engine::BoneTransform& a, const engine::BoneTransform& b,
                          float tolerance = 1e-4f) {
  auto near = [&](float x, float y) {
    return std::fabs(x - y) <= tolerance * (1.0f + std::fabs(x));
  };
  for (int c = 0; c < 3; ++c) {
    if (!near(a.translation[c], b.translation[c]) || !near(a.scale[c], b.scale[c])) return false;
  }
  for (int c = 0; c < 4; ++c)
    if (!near(a.rotation[c], b.rotation[c])) return false;
  return true;
}

// The angle between two normals in radians, accurate for small angles (acos of the dot is not).
inline float NormalAngle(const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 x = glm::normalize(a), y = glm::normalize(b);
  return std::atan2(glm::length(glm::cross(x, y)), glm::dot(x, y));
}

// The triangles of `a` and `b` are the same, each allowing its three indices to be rotated (the
// index codec may rotate a triangle; its winding stays).
inline void ExpectSameTriangles(const std::vector<uint32_t>& a, const std::vector<uint32_t>& b) {
  ASSERT_EQ(a.size(), b.size());
  if (a.size() % 3 != 0) {
    EXPECT_EQ(a, b);
    return;
  }
  for (size_t t = 0; t < a.size(); t += 3) {
    bool same = false;
    for (size_t r = 0; r < 3; ++r) {
      same = same ||
             (a[t] == b[t + r] && a[t + 1] == b[t + (r + 1) % 3] && a[t + 2] == b[t + (r + 2) % 3]);
    }
    EXPECT_TRUE(same) << "triangle " << t / 3 << ": " << a[t] << " " << a[t + 1] << " " << a[t + 2]
                      << " against " << b[t] << " " << b[t + 1] << " " << b[t + 2];
  }
}

// Vertices written and read back: `b` is `a` quantised (vertex_quantization.h), so each value is
// within one code of its range (positions, UVs: the range over `a`; weights: 1/65535, normals:
// the octahedral codes' angle), and joints are equal.
inline void ExpectSameVertices(const std::vector<engine::SkinnedVertex>& a,
                               const std::vector<engine::SkinnedVertex>& b) {
  ASSERT_EQ(a.size(), b.size());
  if (a.empty()) return;
  glm::vec3 low = a[0].position, high = a[0].position;
  glm::vec2 uvLow = a[0].uv, uvHigh = a[0].uv;
  for (const auto& v : a) {
    low = glm::min(low, v.position), high = glm::max(high, v.position);
    uvLow = glm::min(uvLow, v.uv), uvHigh = glm::max(uvHigh, v.uv);
  }
  // One code, plus float rounding of values of this magnitude.
  const float slop = 4.0f * std::numeric_limits<float>::epsilon();
  const glm::vec3 step = (high - low) / 65535.0f + slop * glm::max(glm::abs(low), glm::abs(high));
  const glm::vec2 uvStep =
      (uvHigh - uvLow) / 65535.0f + slop * glm::max(glm::abs(uvLow), glm::abs(uvHigh));
  for (size_t i = 0; i < a.size(); ++i) {
    const auto &x = a[i], &y = b[i];
    for (int c = 0; c < 3; ++c) EXPECT_LE(std::abs(x.position[c] - y.position[c]), step[c]) << i;
    EXPECT_LE(NormalAngle(x.normal, y.normal), kNormalAngleBound) << i;
    for (int c = 0; c < 2; ++c) EXPECT_LE(std::abs(x.uv[c] - y.uv[c]), uvStep[c]) << i;
    EXPECT_EQ(0, std::memcmp(x.joints, y.joints, sizeof x.joints)) << i;
    const float sum = x.weights.x + x.weights.y + x.weights.z + x.weights.w;
    for (int c = 0; c < 4; ++c) {
      EXPECT_LE(std::abs(x.weights[c] / sum - y.weights[c]), kWeightBound) << i;
    }
  }
}

inline void ExpectSameModel(const engine::ModelData& a, const engine::ModelData& b) {
  ExpectSameVertices(a.vertices, b.vertices);
  ExpectSameTriangles(a.indices, b.indices);
  ASSERT_EQ(a.parts.size(), b.parts.size());
  for (size_t i = 0; i < a.parts.size(); ++i) {
    EXPECT_EQ(a.parts[i].firstIndex, b.parts[i].firstIndex);
    EXPECT_EQ(a.parts[i].indexCount, b.parts[i].indexCount);
    EXPECT_EQ(a.parts[i].firstVertex, b.parts[i].firstVertex);
    EXPECT_EQ(a.parts[i].vertexCount, b.parts[i].vertexCount);
    EXPECT_EQ(a.parts[i].material, b.parts[i].material);
  }
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (size_t i = 0; i < a.meshes.size(); ++i) {
    EXPECT_EQ(a.meshes[i].name, b.meshes[i].name);
    EXPECT_EQ(a.meshes[i].firstPart, b.meshes[i].firstPart);
    EXPECT_EQ(a.meshes[i].partCount, b.meshes[i].partCount);
  }
  ASSERT_EQ(a.materials.size(), b.materials.size());
  for (size_t i = 0; i < a.materials.size(); ++i) {
    EXPECT_EQ(a.materials[i].name, b.materials[i].name);
    EXPECT_EQ(a.materials[i].diffuseColor, b.materials[i].diffuseColor);
    EXPECT_EQ(a.materials[i].specularColor, b.materials[i].specularColor);
    EXPECT_EQ(a.materials[i].specularPower, b.materials[i].specularPower);
    EXPECT_EQ(a.materials[i].texture, b.materials[i].texture);
    EXPECT_EQ(a.materials[i].uvTile, b.materials[i].uvTile);
  }
  ASSERT_EQ(a.textures.size(), b.textures.size());
  for (size_t i = 0; i < a.textures.size(); ++i) {
    EXPECT_EQ(a.textures[i].name, b.textures[i].name);
    EXPECT_EQ(a.textures[i].width, b.textures[i].width);
    EXPECT_EQ(a.textures[i].height, b.textures[i].height);
    EXPECT_EQ(a.textures[i].rgba, b.textures[i].rgba);
  }
  EXPECT_EQ(a.boundsMin, b.boundsMin);
  EXPECT_EQ(a.boundsMax, b.boundsMax);
  const auto &s = a.skeleton, &t = b.skeleton;
  EXPECT_EQ(engine::ToVector(s.BoneNames()), engine::ToVector(t.BoneNames()));
  EXPECT_EQ(engine::ToVector(s.BonesParent()), engine::ToVector(t.BonesParent()));
  EXPECT_EQ(engine::ToVector(s.BonesIsJoint()), engine::ToVector(t.BonesIsJoint()));
  ASSERT_EQ(s.BonesBindPose().size(), t.BonesBindPose().size());
  for (size_t i = 0; i < s.BonesBindPose().size(); ++i) {
    EXPECT_TRUE(SameTransform(s.BonesBindPose()[i], t.BonesBindPose()[i])) << "bone " << i;
  }
  EXPECT_EQ(engine::ToVector(s.BonesInverseBindPose()), engine::ToVector(t.BonesInverseBindPose()));
  ASSERT_EQ(s.Animations().size(), t.Animations().size());
  for (size_t c = 0; c < s.Animations().size(); ++c) {
    const auto &x = s.Animations()[c], &y = t.Animations()[c];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.duration, y.duration);
    ASSERT_EQ(x.keyframes.size(), y.keyframes.size());
    for (size_t k = 0; k < x.keyframes.size(); ++k) {
      EXPECT_EQ(x.keyframes[k].time, y.keyframes[k].time);
      EXPECT_EQ(x.keyframes[k].bone, y.keyframes[k].bone);
      EXPECT_TRUE(NearTransform(x.keyframes[k].transform, y.keyframes[k].transform)) << k;
    }
    ASSERT_EQ(x.tracks.size(), y.tracks.size());
    for (size_t k = 0; k < x.tracks.size(); ++k) {
      EXPECT_EQ(x.tracks[k].bone, y.tracks[k].bone);
      EXPECT_EQ(x.tracks[k].target, y.tracks[k].target);
      EXPECT_EQ(x.tracks[k].interpolation, y.tracks[k].interpolation);
      ASSERT_EQ(x.tracks[k].keyCount, y.tracks[k].keyCount);
      ASSERT_TRUE(x.RunsInRange(x.tracks[k]) && y.RunsInRange(y.tracks[k]));
      for (size_t i = 0; i < x.tracks[k].KeyCount(); ++i)
        EXPECT_EQ(x.Times(x.tracks[k])[i], y.Times(y.tracks[k])[i]);
      for (size_t i = 0; i < x.tracks[k].ValueCount(); ++i) {
        const glm::vec4 a = engine::KeyValue(x, x.tracks[k], i);
        const glm::vec4 b = engine::KeyValue(y, y.tracks[k], i);
        for (int c = 0; c < 4; ++c)
          EXPECT_NEAR(a[c], b[c], 1e-4f * (1.0f + std::fabs(a[c])))
              << "track " << k << " value " << i;
      }
    }
  }
}

// Offset of the payload of the section with `tag`, or 0 when absent.
inline size_t FindSection(const std::vector<uint8_t>& bytes, uint32_t tag,
                          uint32_t* length = nullptr) {
  size_t at = engine::content_format::kHeaderSize;
  while (at + engine::content_format::kSectionHeaderSize <= bytes.size()) {
    uint32_t sectionTag = engine::LoadU32(&bytes[at]);
    uint32_t sectionLength = engine::LoadU32(&bytes[at + 8]);
    if (sectionTag == tag) {
      if (length) *length = sectionLength;
      return at + engine::content_format::kSectionHeaderSize;
    }
    at += engine::content_format::kSectionHeaderSize + sectionLength;
  }
  return 0;
}

// Recomputes every section checksum, so that edits reach the type readers' own checks.
inline void Reseal(std::vector<uint8_t>& bytes) {
  size_t at = engine::content_format::kHeaderSize;
  while (at + engine::content_format::kSectionHeaderSize <= bytes.size()) {
    uint32_t length = engine::LoadU32(&bytes[at + 8]);
    size_t payload = at + engine::content_format::kSectionHeaderSize;
    if (length > bytes.size() - payload) return;
    uint32_t crc = uint32_t(crc32(0L, bytes.data() + payload, uInt(length)));
    for (int i = 0; i < 4; ++i) bytes[at + 12 + size_t(i)] = uint8_t(crc >> (8 * i));
    at = payload + length;
  }
}

inline void PutU32(std::vector<uint8_t>& bytes, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) bytes[at + size_t(i)] = uint8_t(v >> (8 * i));
}

// A fresh, empty folder under the system temp folder, removed when the test ends.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    // The process id keeps test runs that happen at the same time out of each other's folders.
    std::string name = std::string("walker-") + std::to_string(::getpid()) + "-" +
                       (info ? info->test_suite_name() + std::string("-") + info->name() : "test");
    for (char& c : name) {
      if (c == '/') c = '_';
    }
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& Path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// The sample model with its first clip keyed 12 times (so the writer quantises it): one key time
// run, a linear rotation about y (w the largest component throughout), and a cubic translation.
inline engine::ModelData MakeKeyedSampleModel() {
  engine::ModelData m = MakeSampleModel();
  engine::RawAnimatedModel raw = m.skeleton.ToRaw();
  engine::AnimationData& clip = raw.animations[0];
  clip = engine::AnimationData();
  clip.name = "wave";
  clip.duration = 11.0f;
  std::vector<float> times;
  std::vector<glm::vec4> rotations, translations;
  for (int k = 0; k < 12; ++k) {
    times.push_back(float(k));
    const float half = 0.01f * k;  // a small turn, so quantising it moves the mesh little
    rotations.emplace_back(0.0f, std::sin(half), 0.0f, std::cos(half));
    translations.emplace_back(0.1f * k, 0.0f, 0.0f, 0.0f);  // in-tangent
    translations.emplace_back(0.1f * k, 2.0f, 0.05f * k, 0.0f);
    translations.emplace_back(0.0f, 0.1f * k, 0.0f, 0.0f);  // out-tangent
  }
  engine::AddTrack(clip, 1, engine::TrackTarget::kRotation, engine::Interpolation::kLinear, times,
                   rotations);
  engine::AddTrack(clip, 2, engine::TrackTarget::kTranslation, engine::Interpolation::kCubicSpline,
                   times, translations);
  engine::BuildKeyframes(clip, raw.bonesBindPose);
  m.skeleton = engine::AnimatedModelData::Build(std::move(raw), "keyed sample model");
  return m;
}

}  // namespace content_test
