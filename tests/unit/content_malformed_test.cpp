// Hostile and corrupt .model files: every case gives a ContentError (file, problem, offset) and
// never a crash or an out-of-bounds read (run these under the sanitizer build too).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <stdexcept>

#include "content_test_model.h"
#include "engine/content/animation_track.h"
#include "engine/content/content_format.h"
#include "engine/content/keyframe_list.h"
#include "engine/content/model_reader.h"
#include "tools/pipeline/model_writer.h"

namespace {

namespace cf = engine::content_format;
using content_test::FindSection;
using content_test::MakeSampleModel;
using content_test::PutU32;
using content_test::Reseal;

engine::ModelData Read(const std::vector<uint8_t>& bytes) {
  return engine::ReadModel(bytes.data(), bytes.size(), "test.model");
}

// Expects a ContentError for test.model whose problem mentions `words`; returns its offset.
uint64_t ExpectError(const std::vector<uint8_t>& bytes, const std::string& words) {
  try {
    Read(bytes);
  } catch (const engine::ContentError& e) {
    EXPECT_EQ(e.File(), "test.model");
    EXPECT_NE(e.Problem().find(words), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("test.model"), std::string::npos);
    return e.Offset();
  }
  ADD_FAILURE() << "no error for a file that should mention '" << words << "'";
  return engine::ContentError::kNoOffset;
}

using SkeletonEdit = std::function<void(engine::RawAnimatedModel&)>;

// The sample model with its skeleton edited in editable form and built again.
engine::ModelData EditedSample(const SkeletonEdit& edit) {
  engine::ModelData m = MakeSampleModel();
  engine::RawAnimatedModel raw = m.skeleton.ToRaw();
  edit(raw);
  m.skeleton = engine::AnimatedModelData::Build(std::move(raw), "edited sample");
  return m;
}

// The sample model's file with one field overwritten by `value`: a runtime model cannot hold what
// the reader must refuse, so the field is found as the first byte of section `tag` that a valid
// edit (`locate`, which changes only that field's lowest byte) changes.
std::vector<uint8_t> SampleWithField(uint32_t tag, const SkeletonEdit& locate, uint32_t value) {
  std::vector<uint8_t> bytes = pipeline::WriteModel(MakeSampleModel());
  const std::vector<uint8_t> moved = pipeline::WriteModel(EditedSample(locate));
  EXPECT_EQ(bytes.size(), moved.size());
  size_t at = FindSection(bytes, tag);
  while (at < bytes.size() && bytes[at] == moved[at]) ++at;
  EXPECT_LT(at + 4, bytes.size());
  if (at + 4 < bytes.size()) PutU32(bytes, at, value);
  Reseal(bytes);
  return bytes;
}

uint32_t FloatBits(float v) {
  uint32_t bits;
  std::memcpy(&bits, &v, 4);
  return bits;
}

// What a successful read must always satisfy, whatever the bytes were.
void ExpectConsistent(const engine::ModelData& m) {
  const size_t bones = m.skeleton.BoneCount();
  for (size_t i = 0; i < bones; ++i) EXPECT_LT(m.skeleton.BonesParent()[i], int32_t(i));
  for (const auto& v : m.vertices) {
    for (uint16_t j : v.joints) EXPECT_LT(j, bones);
  }
  for (const auto& p : m.parts) {
    ASSERT_LE(uint64_t(p.firstIndex) + p.indexCount, m.indices.size());
    for (uint32_t i = 0; i < p.indexCount; ++i)
      EXPECT_LT(m.indices[p.firstIndex + i], p.vertexCount);
    EXPECT_LT(p.material, m.materials.size());
  }
  for (const auto& t : m.textures) EXPECT_EQ(t.rgba.size(), size_t(t.width) * t.height * 4);
  for (const auto& clip : m.skeleton.Animations()) {
    for (const auto& k : clip.keyframes) EXPECT_LT(k.bone, bones);
    for (const auto& t : clip.tracks) EXPECT_TRUE(clip.RunsInRange(t));
  }
}

TEST(ContentMalformed, EveryTruncationIsAnError) {
  const std::vector<uint8_t> bytes = pipeline::WriteModel(MakeSampleModel());
  for (size_t size = 0; size < bytes.size(); ++size) {
    std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + long(size));
    EXPECT_THROW(Read(cut), engine::ContentError) << "size " << size;
  }
}

TEST(ContentMalformed, FlippedBytesAreCaughtByTheChecksum) {
  const std::vector<uint8_t> bytes = pipeline::WriteModel(MakeSampleModel());
  for (size_t at = cf::kHeaderSize; at < bytes.size(); ++at) {
    std::vector<uint8_t> flipped = bytes;
    flipped[at] ^= 0x5A;
    EXPECT_THROW(Read(flipped), engine::ContentError) << "byte " << at;
  }
}

TEST(ContentMalformed, FlippedBytesBehindAValidChecksumNeverCrash) {
  // Resealing after the flip gets past the checksum into the type readers' own checks: each file
  // must then be either refused or, when the flip is harmless, read into consistent data.
  const std::vector<uint8_t> bytes = pipeline::WriteModel(MakeSampleModel());
  size_t refused = 0;
  for (uint8_t mask : {uint8_t(0x01), uint8_t(0x80), uint8_t(0xFF)}) {
    for (size_t at = 0; at < bytes.size(); ++at) {
      std::vector<uint8_t> flipped = bytes;
      flipped[at] ^= mask;
      Reseal(flipped);
      try {
        ExpectConsistent(Read(flipped));
      } catch (const engine::ContentError& e) {
        ++refused;
        EXPECT_FALSE(e.Problem().empty());
      }
    }
  }
  // Both outcomes occur: flips in counts, indices and tags are refused; flips inside names, pixels
  // or float values give a different but consistent model.
  EXPECT_GT(refused, 0u);
  EXPECT_LT(refused, 3 * bytes.size());
}

TEST(ContentMalformed, WrongMagicVersionAndByteOrder) {
  const std::vector<uint8_t> good = pipeline::WriteModel(MakeSampleModel());
  std::vector<uint8_t> bytes = good;
  bytes[0] = 'X';
  EXPECT_EQ(ExpectError(bytes, "magic"), 0u);
  bytes = good;
  bytes[4] = cf::kFormatVersion + 1;
  EXPECT_EQ(ExpectError(bytes, "format version"), 4u);
  bytes = good;
  std::swap(bytes[6], bytes[7]);
  EXPECT_EQ(ExpectError(bytes, "byte order"), 6u);
  bytes = good;
  bytes[8] = 'X';
  EXPECT_EQ(ExpectError(bytes, "content type"), 8u);
  bytes = good;
  bytes[12] = 9;
  EXPECT_EQ(ExpectError(bytes, "version 9"), 12u);
  // A section written by a newer type writer.
  bytes = good;
  size_t mesh = FindSection(bytes, cf::kMeshSection);
  bytes[mesh - 12] = cf::kMeshVersion + 1;
  EXPECT_EQ(ExpectError(bytes, "section version"), mesh);
}

TEST(ContentMalformed, HugeCountsAreRefusedBeforeAllocating) {
  const std::vector<uint8_t> good = pipeline::WriteModel(MakeSampleModel());
  struct Case {
    uint32_t section;
    size_t offset;  // of the count within the section payload
    const char* words;
  };
  const Case cases[] = {
      {cf::kMeshSection, 24, "vertex count"},    {cf::kSkeletonSection, 0, "bone count"},
      {cf::kAnimationSection, 0, "clip count"},  {cf::kMaterialSection, 0, "material count"},
      {cf::kTextureSection, 0, "texture count"},
  };
  for (const Case& c : cases) {
    for (uint32_t count : {0xFFFFFFFFu, 0x7FFFFFFFu, 1000u}) {
      std::vector<uint8_t> bytes = good;
      size_t at = FindSection(bytes, c.section) + c.offset;
      PutU32(bytes, at, count);
      Reseal(bytes);
      EXPECT_EQ(ExpectError(bytes, c.words), at) << c.words << " " << count;
    }
  }
  // A section length past the end of the file.
  std::vector<uint8_t> bytes = good;
  PutU32(bytes, FindSection(bytes, cf::kTextureSection) - 8, 0xFFFFFFF0u);
  ExpectError(bytes, "runs past the end");
}

// The sample model's mesh section (raw records, 8-bit joints, quantised UVs): bounds, vertex
// count, the four format bytes, the position and UV ranges, the stream length, the records.
constexpr size_t kVertexCountAt = 24;
constexpr size_t kUvEncodingAt = 28;
constexpr size_t kJointWidthAt = 29;
constexpr size_t kVertexEncodingAt = 30;
constexpr size_t kPositionRangeAt = 32;
constexpr size_t kUvRangeAt = 56;
constexpr size_t kVertexStreamAt = 76;
constexpr size_t kSampleRecordSize = 24;
constexpr size_t kRecordJointsAt = 14;
constexpr size_t kRecordWeightsAt = 18;
// Those tests edit records in place, so the streams are written without the codecs.
const pipeline::WriteOptions kRawStreams{{false, false}};

TEST(ContentMalformed, OutOfRangeJointIndex) {
  engine::ModelData m = MakeSampleModel();
  m.vertices[3].joints[2] = 3;  // three bones
  std::vector<uint8_t> bytes = pipeline::WriteModel(m, kRawStreams);
  uint64_t at = ExpectError(bytes, "vertex 3 joint index 3 is out of range");
  size_t mesh = FindSection(bytes, cf::kMeshSection);
  ASSERT_EQ(bytes[mesh + kVertexEncodingAt], cf::kRawVertices);
  EXPECT_EQ(at, mesh + kVertexStreamAt + 3 * kSampleRecordSize);
  // A wide joint code, past any 8-bit one, is caught the same way.
  m.vertices[3].joints[2] = 300;
  ExpectError(pipeline::WriteModel(m, kRawStreams), "vertex 3 joint index 300 is out of range");
}

TEST(ContentMalformed, QuantisedVertexFieldsAreChecked) {
  const std::vector<uint8_t> good = pipeline::WriteModel(MakeSampleModel(), kRawStreams);
  const size_t mesh = FindSection(good, cf::kMeshSection);
  ASSERT_EQ(good[mesh + kUvEncodingAt], 0);
  ASSERT_EQ(good[mesh + kJointWidthAt], 1);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  auto patched = [&](size_t at, auto value) {
    std::vector<uint8_t> bytes = good;
    std::memcpy(&bytes[mesh + at], &value, sizeof value);
    Reseal(bytes);
    return bytes;
  };
  EXPECT_EQ(ExpectError(patched(kUvEncodingAt, uint8_t(2)), "unknown uv encoding 2"),
            mesh + kUvEncodingAt);
  EXPECT_EQ(ExpectError(patched(kJointWidthAt, uint8_t(4)), "joint width 4"), mesh + kJointWidthAt);
  EXPECT_EQ(ExpectError(patched(kVertexEncodingAt, uint8_t(7)), "unknown vertex encoding 7"),
            mesh + kVertexEncodingAt);
  ExpectError(patched(kVertexEncodingAt + 1, uint8_t(1)), "reserved byte is not 0");
  // NaN, infinite, inverted and overflowing ranges.
  EXPECT_EQ(ExpectError(patched(kPositionRangeAt + 4, nan), "position range is not a finite"),
            mesh + kPositionRangeAt + 4);
  ExpectError(patched(kUvRangeAt, std::numeric_limits<float>::infinity()), "uv range");
  ExpectError(patched(kPositionRangeAt, 100.0f), "position range is inverted");
  ExpectError(patched(kUvRangeAt + 8, -5.0f), "uv range is inverted");
  std::vector<uint8_t> wide = patched(kPositionRangeAt, -3e38f);
  const float huge = 3e38f;
  std::memcpy(&wide[mesh + kPositionRangeAt + 12], &huge, 4);
  Reseal(wide);
  ExpectError(wide, "position range is inverted or too wide on axis 0");
  // The stream length must match the raw records exactly.
  ExpectError(patched(kVertexStreamAt - 4, uint32_t(5 * kSampleRecordSize - 1)),
              "vertex count 5 does not fit the vertex stream's 119 bytes");
  // A width flag that makes the records larger than the stream.
  ExpectError(patched(kJointWidthAt, uint8_t(2)), "does not fit the vertex stream");
  // Three weight codes summing past 65535.
  std::vector<uint8_t> bytes = good;
  const size_t weights = mesh + kVertexStreamAt + 2 * kSampleRecordSize + kRecordWeightsAt;
  for (size_t i = 0; i < 6; ++i) bytes[weights + i] = 0xFF;
  Reseal(bytes);
  EXPECT_EQ(ExpectError(bytes, "vertex 2 weights sum past 1"),
            mesh + kVertexStreamAt + 2 * kSampleRecordSize);
  // A joint code past the skeleton, written straight into the record.
  bytes = good;
  bytes[mesh + kVertexStreamAt + kRecordJointsAt + 1] = 9;
  Reseal(bytes);
  ExpectError(bytes, "vertex 0 joint index 9 is out of range (3 bones)");
}

TEST(ContentMalformed, FloatUvsWhereSixteenBitsWouldMoveATexel) {
  // UVs spread over thousands of tiles: 16 bits across that range would move a texel.
  engine::ModelData m = MakeSampleModel();
  m.vertices[4].uv = glm::vec2(5000.0f, -3000.0f);
  m.materials[1].uvTile = glm::vec2(100.0f, 1.0f);
  std::vector<uint8_t> bytes = pipeline::WriteModel(m, kRawStreams);
  const size_t mesh = FindSection(bytes, cf::kMeshSection);
  ASSERT_EQ(bytes[mesh + kUvEncodingAt], 1);  // f32
  const engine::ModelData back = Read(bytes);
  for (size_t i = 0; i < m.vertices.size(); ++i) EXPECT_EQ(back.vertices[i].uv, m.vertices[i].uv);
  // A float UV that is not finite is refused, naming the vertex.
  const size_t floatRecord = 6 + 4 + 8 + 4 + 6;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&bytes[mesh + kVertexStreamAt + 3 * floatRecord + 10 + 4], &nan, 4);
  Reseal(bytes);
  EXPECT_EQ(ExpectError(bytes, "vertex 3 uv is not finite"),
            mesh + kVertexStreamAt + 3 * floatRecord);
}

TEST(ContentMalformed, IndexEncodingAndLevelOfDetailRoom) {
  const std::vector<uint8_t> good = pipeline::WriteModel(MakeSampleModel(), kRawStreams);
  const size_t mesh = FindSection(good, cf::kMeshSection);
  const size_t indices = mesh + kVertexStreamAt + 5 * kSampleRecordSize;  // the index count
  ASSERT_EQ(engine::LoadU32(&good[indices]), 6u);
  ASSERT_EQ(good[indices + 4], cf::kIndices16);
  std::vector<uint8_t> bytes = good;
  bytes[indices + 4] = 9;
  Reseal(bytes);
  EXPECT_EQ(ExpectError(bytes, "unknown index encoding 9"), indices + 4);
  bytes = good;
  bytes[indices + 4] = cf::kIndices32;  // twice the bytes the stream has
  Reseal(bytes);
  EXPECT_EQ(ExpectError(bytes, "index count 6 does not fit the index stream's 12 bytes"), indices);
  bytes = good;
  bytes[indices + 6] = 1;
  Reseal(bytes);
  ExpectError(bytes, "reserved byte is not 0");
  // Codec-encoded indices must be whole triangles.
  bytes = good;
  bytes[indices + 4] = cf::kMeshoptIndices;
  PutU32(bytes, indices, 5);
  Reseal(bytes);
  ExpectError(bytes, "index count 5 is not whole triangles");
  // The parts follow the 12 index bytes; each ends with its count of extra index sets.
  const size_t parts = indices + 12 + 12;
  ASSERT_EQ(engine::LoadU32(&good[parts]), 2u);
  bytes = good;
  PutU32(bytes, parts + 4 + cf::kPartRecordSize + 20, 2);
  Reseal(bytes);
  EXPECT_EQ(ExpectError(bytes, "part 1 has 2 extra index sets (this build reads none)"),
            parts + 4 + cf::kPartRecordSize + 20);
}

// A grid big enough that meshoptimizer's codecs make its vertices and indices smaller; `size` x
// `size` quads.
engine::ModelData MakeGridModel(int size) {
  engine::ModelData m = MakeSampleModel();
  m.vertices.clear();
  m.indices.clear();
  for (int y = 0; y <= size; ++y) {
    for (int x = 0; x <= size; ++x) {
      engine::SkinnedVertex v;
      v.position = glm::vec3(0.1f * x, 0.05f * float(x * y % 7), 0.1f * y);
      v.normal = glm::normalize(glm::vec3(0.1f * x - 1.0f, 1.0f, 0.05f * y));
      v.uv = glm::vec2(float(x) / float(size), float(y) / float(size));
      v.joints[0] = uint16_t(x % 3);
      v.joints[1] = uint16_t(y % 3);
      v.weights = glm::vec4(1.0f - float(y) / float(2 * size), float(y) / float(2 * size), 0, 0);
      m.vertices.push_back(v);
    }
  }
  const uint32_t row = uint32_t(size + 1);
  for (uint32_t y = 0; y < uint32_t(size); ++y) {
    for (uint32_t x = 0; x < uint32_t(size); ++x) {
      const uint32_t a = y * row + x;
      m.indices.insert(m.indices.end(), {a, a + 1, a + row, a + 1, a + row + 1, a + row});
    }
  }
  const uint32_t vertexCount = row * row, indexCount = uint32_t(m.indices.size());
  m.parts = {{0, indexCount, 0, vertexCount, 0}};
  m.meshes = {{"grid", 0, 1}};
  return m;
}

// Offset of the index count in a mesh section (the vertex stream's length is stored before it).
size_t IndexCountAt(const std::vector<uint8_t>& bytes, size_t mesh) {
  return mesh + kVertexStreamAt + engine::LoadU32(&bytes[mesh + kVertexStreamAt - 4]);
}

TEST(ContentMalformed, CodecStreamsAreChecked) {
  const engine::ModelData grid = MakeGridModel(12);
  const std::vector<uint8_t> good = pipeline::WriteModel(grid, {{true, true}});
  const size_t mesh = FindSection(good, cf::kMeshSection);
  ASSERT_EQ(good[mesh + kVertexEncodingAt], cf::kMeshoptVertices);
  const size_t indices = IndexCountAt(good, mesh);
  ASSERT_EQ(good[indices + 4], cf::kMeshoptIndices);
  content_test::ExpectSameVertices(grid.vertices, Read(good).vertices);
  content_test::ExpectSameTriangles(grid.indices, Read(good).indices);

  // Every truncation of either stream, with the length and checksum made to agree.
  const uint32_t vertexBytes = engine::LoadU32(&good[mesh + kVertexStreamAt - 4]);
  for (uint32_t cut = 1; cut < vertexBytes; cut += 7) {
    std::vector<uint8_t> bytes = good;
    bytes.erase(bytes.begin() + long(mesh + kVertexStreamAt + vertexBytes - cut),
                bytes.begin() + long(mesh + kVertexStreamAt + vertexBytes));
    PutU32(bytes, mesh + kVertexStreamAt - 4, vertexBytes - cut);
    PutU32(bytes, mesh - 8, engine::LoadU32(&bytes[mesh - 8]) - cut);
    Reseal(bytes);
    try {
      Read(bytes);
      ADD_FAILURE() << "a vertex stream cut by " << cut << " bytes was read";
    } catch (const engine::ContentError& e) {
      EXPECT_EQ(e.File(), "test.model");
      const std::string problem = e.Problem();
      EXPECT_TRUE(problem.find("vertex stream does not decode") != std::string::npos ||
                  problem.find("does not fit the vertex stream") != std::string::npos)
          << problem;
    }
  }
  const uint32_t indexBytes = engine::LoadU32(&good[indices + 8]);
  for (uint32_t cut = 1; cut < indexBytes; cut += 5) {
    std::vector<uint8_t> bytes = good;
    bytes.erase(bytes.begin() + long(indices + 12 + indexBytes - cut),
                bytes.begin() + long(indices + 12 + indexBytes));
    PutU32(bytes, indices + 8, indexBytes - cut);
    PutU32(bytes, mesh - 8, engine::LoadU32(&bytes[mesh - 8]) - cut);
    Reseal(bytes);
    try {
      Read(bytes);
      ADD_FAILURE() << "an index stream cut by " << cut << " bytes was read";
    } catch (const engine::ContentError& e) {
      EXPECT_EQ(e.File(), "test.model");
      const std::string problem = e.Problem();
      EXPECT_TRUE(problem.find("index stream does not decode") != std::string::npos ||
                  problem.find("does not fit the index stream") != std::string::npos)
          << problem;
    }
  }
  // Damaged codec bytes behind a valid checksum: refused, or decoded into consistent data (the
  // joints, weights and indices are checked after decoding).
  size_t refused = 0, read = 0;
  for (size_t at = mesh + kVertexStreamAt; at < indices + 12 + indexBytes; ++at) {
    std::vector<uint8_t> bytes = good;
    bytes[at] ^= 0xA5;
    Reseal(bytes);
    try {
      ExpectConsistent(Read(bytes));
      ++read;
    } catch (const engine::ContentError& e) {
      ++refused;
      EXPECT_EQ(e.File(), "test.model");
    }
  }
  EXPECT_GT(refused, 0u);
  EXPECT_GT(read, 0u);
  // The whole file cut anywhere, checksums as written: an error naming the file.
  for (size_t size = 0; size < good.size(); ++size) {
    const std::vector<uint8_t> cut(good.begin(), good.begin() + long(size));
    try {
      Read(cut);
      ADD_FAILURE() << "a codec file cut to " << size << " bytes was read";
    } catch (const engine::ContentError& e) {
      EXPECT_EQ(e.File(), "test.model") << size;
    }
  }
  // A huge vertex count over a short codec stream is refused before anything is allocated.
  std::vector<uint8_t> bytes = good;
  PutU32(bytes, mesh + kVertexCountAt, cf::kMaxVertices);
  Reseal(bytes);
  EXPECT_EQ(ExpectError(bytes, "does not fit the vertex stream"), mesh + kVertexCountAt);
}

TEST(ContentMalformed, WideJointsAndIndicesReadBack) {
  // Over 256 bones: 16-bit joints; a part over 65536 vertices: 32-bit (or codec) indices.
  engine::ModelData m = MakeGridModel(4);
  engine::RawAnimatedModel s = m.skeleton.ToRaw();
  s.animations.clear();
  while (s.BoneCount() < 300) {
    s.boneNames.push_back("extra" + std::to_string(s.BoneCount()));
    s.bonesParent.push_back(0);
    s.bonesIsJoint.push_back(1);
    s.bonesBindPose.push_back(s.bonesBindPose[0]);
    s.bonesInverseBindPose.push_back(glm::mat4(1.0f));
  }
  m.skeleton = engine::AnimatedModelData::Build(std::move(s), "grid");
  m.vertices[7].joints[2] = 299;
  m.vertices[7].weights = glm::vec4(0.5f, 0.25f, 0.25f, 0.0f);
  const std::vector<uint8_t> bytes = pipeline::WriteModel(m);
  EXPECT_EQ(bytes[FindSection(bytes, cf::kMeshSection) + kJointWidthAt], 2);
  const engine::ModelData back = Read(bytes);
  content_test::ExpectSameVertices(m.vertices, back.vertices);
  EXPECT_EQ(back.vertices[7].joints[2], 299);
}

TEST(ContentMalformed, NaNAndInfinityInKeysAndTransforms) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  // A non-finite key time cannot be built into a model, so it is written into the file.
  const SkeletonEdit secondKeyTime = [](engine::RawAnimatedModel& raw) {
    engine::AnimationData& clip = raw.animations[0];
    clip.Times(clip.tracks[0])[1] = std::nextafter(1.0f, 2.0f);
  };
  ExpectError(SampleWithField(cf::kAnimationSection, secondKeyTime, FloatBits(nan)), "key time");
  ExpectError(pipeline::WriteModel(EditedSample([&](engine::RawAnimatedModel& raw) {
                engine::AnimationData& clip = raw.animations[0];
                clip.Values(clip.tracks[1])[4].x = nan;
              })),
              "not finite");
  ExpectError(pipeline::WriteModel(EditedSample(
                  [&](engine::RawAnimatedModel& raw) { raw.bonesBindPose[1].scale.z = nan; })),
              "bind pose");
  ExpectError(pipeline::WriteModel(EditedSample([&](engine::RawAnimatedModel& raw) {
                raw.bonesInverseBindPose[2][3][0] = -inf;
              })),
              "inverse bind");
  engine::ModelData m;
  // Vertices are quantised by the writer, which refuses what it cannot store.
  m = MakeSampleModel();
  m.vertices[0].position.x = nan;
  EXPECT_THROW(pipeline::WriteModel(m), std::invalid_argument);
  m = MakeSampleModel();
  m.vertices[2].uv.y = inf;
  EXPECT_THROW(pipeline::WriteModel(m), std::invalid_argument);
}

TEST(ContentMalformed, SemanticRanges) {
  // Bone 2's parent made bone 2 itself; a runtime model cannot hold it, so it goes into the file.
  ExpectError(
      SampleWithField(
          cf::kSkeletonSection, [](engine::RawAnimatedModel& raw) { raw.bonesParent[2] = 0; }, 2),
      "not an earlier bone");
  engine::ModelData m = MakeSampleModel();
  m.indices[4] = 3;  // the second part has 3 vertices
  ExpectError(pipeline::WriteModel(m), "past its part");
  m = MakeSampleModel();
  m.parts[1].firstVertex = 4;
  ExpectError(pipeline::WriteModel(m), "vertex range");
  m = MakeSampleModel();
  m.parts[0].material = 2;
  ExpectError(pipeline::WriteModel(m), "material 2");
  m = MakeSampleModel();
  m.materials[1].texture = 1;
  ExpectError(pipeline::WriteModel(m), "texture index 1");
  m = MakeSampleModel();
  m.textures[0].rgba.pop_back();
  EXPECT_THROW(pipeline::WriteModel(m), std::invalid_argument);
  m = MakeSampleModel();
  m.meshes[1].partCount = 2;
  ExpectError(pipeline::WriteModel(m), "part range");
  ExpectError(SampleWithField(
                  cf::kAnimationSection,
                  [](engine::RawAnimatedModel& raw) { raw.animations[0].tracks[0].bone = 0; }, 3),
              "track bone 3");
}

// The texture section of the sample model: count, name "checker", then the fields below.
constexpr size_t kTextureWidthAt = 4 + 4 + 7;
constexpr size_t kTextureEncodingAt = kTextureWidthAt + 8;
constexpr size_t kTextureImageAt = kTextureEncodingAt + 8;

TEST(ContentMalformed, TextureImagesAreChecked) {
  const std::vector<uint8_t> good = pipeline::WriteModel(MakeSampleModel());
  const size_t textures = FindSection(good, cf::kTextureSection);
  ASSERT_EQ(engine::LoadU32(&good[textures + kTextureEncodingAt]), cf::kPngEncoding);
  // A size in the section header that the image does not have.
  std::vector<uint8_t> bytes = good;
  PutU32(bytes, textures + kTextureWidthAt, 3);
  Reseal(bytes);
  EXPECT_EQ(ExpectError(bytes, "image is 2x1, the section says 3x1"), textures + kTextureImageAt);
  // A size over the limits, refused before decoding.
  bytes = good;
  PutU32(bytes, textures + kTextureWidthAt, 9000);
  PutU32(bytes, textures + kTextureWidthAt + 4, 9000);
  Reseal(bytes);
  EXPECT_EQ(ExpectError(bytes, "bad size 9000x9000"), textures + kTextureWidthAt);
  // An encoding this build does not know, and a header that names the wrong one.
  bytes = good;
  PutU32(bytes, textures + kTextureEncodingAt, cf::FourCC('D', 'D', 'S', ' '));
  Reseal(bytes);
  EXPECT_EQ(ExpectError(bytes, "unknown encoding 'DDS '"), textures + kTextureEncodingAt);
  bytes = good;
  PutU32(bytes, textures + kTextureEncodingAt, cf::kJpegEncoding);
  Reseal(bytes);
  EXPECT_EQ(ExpectError(bytes, "is not the JPEG file its header says"), textures + kTextureImageAt);
  // Damage inside the PNG: its chunk lengths and compressed data no longer add up.
  for (size_t at : {size_t(8), size_t(16), size_t(33), size_t(40)}) {
    bytes = good;
    bytes[textures + kTextureImageAt + at] ^= 0xFF;
    Reseal(bytes);
    EXPECT_EQ(ExpectError(bytes, "texture 'checker'"), textures + kTextureImageAt) << at;
  }
}

TEST(ContentMalformed, OlderFilesAreRefusedNamingBothVersions) {
  std::vector<uint8_t> bytes = pipeline::WriteModel(MakeSampleModel());
  bytes[4] = 1;  // the format before textures kept their image files
  EXPECT_EQ(ExpectError(bytes, "unsupported format version 1 (this build reads 3)"), 4u);
  bytes[4] = 2;  // the format before meshes and clip keys were quantised
  EXPECT_EQ(ExpectError(bytes, "unsupported format version 2 (this build reads 3)"), 4u);
  bytes = pipeline::WriteModel(MakeSampleModel());
  const size_t mesh = FindSection(bytes, cf::kMeshSection);
  bytes[mesh - 12] = 1;  // float vertex records
  EXPECT_EQ(ExpectError(bytes, "'MESH' section version 1 (this build reads 2)"), mesh);
  bytes = pipeline::WriteModel(MakeSampleModel());
  const size_t textures = FindSection(bytes, cf::kTextureSection);
  bytes[textures - 12] = 1;
  EXPECT_EQ(ExpectError(bytes, "'TEXR' section version 1 (this build reads 2)"), textures);
  // Version 1 animation sections also held the keyframe list; version 2 held float keys.
  bytes = pipeline::WriteModel(MakeSampleModel());
  const size_t animations = FindSection(bytes, cf::kAnimationSection);
  bytes[animations - 12] = 1;
  EXPECT_EQ(ExpectError(bytes, "'ANIM' section version 1 (this build reads 3)"), animations);
  bytes[animations - 12] = 2;
  EXPECT_EQ(ExpectError(bytes, "'ANIM' section version 2 (this build reads 3)"), animations);
}

// MakeKeyedSampleModel's animation section (key_quantisation.h): clip "wave", its key time run,
// then the rotation track (record, 4 minima and 4 steps, 3 words per key) and the translation
// track.
constexpr size_t kRotationTrackAt = 4 + 8 + 4 + 4 + (4 + 48) + 4;
constexpr size_t kRotationRangeAt = kRotationTrackAt + 12;
constexpr size_t kRotationWordsAt = kRotationRangeAt + 32;
constexpr size_t kTranslationTrackAt = kRotationWordsAt + 12 * 3 * 2;

TEST(ContentMalformed, QuantisedKeysAreChecked) {
  const engine::ModelData keyed = content_test::MakeKeyedSampleModel();
  const std::vector<uint8_t> good = pipeline::WriteModel(keyed);
  const size_t a = FindSection(good, cf::kAnimationSection);
  ASSERT_EQ(good[a + kRotationTrackAt + 6], uint8_t(engine::KeyEncoding::kQuantised));
  ASSERT_EQ(good[a + kTranslationTrackAt + 6], uint8_t(engine::KeyEncoding::kQuantised));
  content_test::ExpectSameModel(keyed, Read(good));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  auto putF32 = [](std::vector<uint8_t>& bytes, size_t at, float v) {
    uint32_t bits;
    std::memcpy(&bits, &v, 4);
    PutU32(bytes, at, bits);
  };
  std::vector<uint8_t> bytes = good;
  bytes[a + kRotationTrackAt + 6] = 2;
  Reseal(bytes);
  EXPECT_EQ(ExpectError(bytes, "unknown track key encoding"), a + kRotationTrackAt + 6);
  // Ranges that are not finite, step backwards, or let a rotation component leave [-1, 1].
  for (size_t at : {kRotationRangeAt, kRotationRangeAt + 20, kTranslationTrackAt + 12 + 12}) {
    bytes = good;
    putF32(bytes, a + at, nan);
    Reseal(bytes);
    EXPECT_EQ(ExpectError(bytes, "is not finite"),
              a + (at < kTranslationTrackAt ? kRotationRangeAt : kTranslationTrackAt + 12))
        << at;
  }
  bytes = good;
  putF32(bytes, a + kRotationRangeAt + 16, -1e-3f);
  Reseal(bytes);
  EXPECT_EQ(ExpectError(bytes, "negative step"), a + kRotationRangeAt);
  bytes = good;
  putF32(bytes, a + kRotationRangeAt + 4, -2.0f);
  Reseal(bytes);
  EXPECT_EQ(ExpectError(bytes, "outside [-1, 1]"), a + kRotationRangeAt);
  // Key 0, (0, 0, 0, 1), made to drop x and keep w at 0.9: x, rebuilt, is smaller than w.
  bytes = good;
  putF32(bytes, a + kRotationRangeAt + 12, 0.9f);  // w's minimum
  putF32(bytes, a + kRotationRangeAt + 28, 0.0f);  // w's step
  const size_t indexWord = a + kRotationWordsAt + 4;
  bytes[indexWord + 1] &= uint8_t(~0x60);  // bits 45-46: the dropped component's index
  Reseal(bytes);
  EXPECT_EQ(ExpectError(bytes, "bad smallest-three index"), a + kRotationWordsAt);
  // Every truncation of a quantised section is refused too.
  for (size_t cut = a + kRotationTrackAt; cut < a + kTranslationTrackAt + 40; cut += 7) {
    bytes.assign(good.begin(), good.begin() + long(cut));
    EXPECT_THROW(Read(bytes), engine::ContentError) << cut;
  }
}

TEST(ContentMalformed, TrailingAndDuplicateSections) {
  std::vector<uint8_t> bytes = pipeline::WriteModel(MakeSampleModel());
  bytes.push_back(0);
  ExpectError(bytes, "unexpected bytes");
  bytes = pipeline::WriteModel(MakeSampleModel());
  // Rename the material section to the texture tag: now one is duplicated and one missing.
  size_t material = FindSection(bytes, cf::kMaterialSection);
  PutU32(bytes, material - 16, cf::kTextureSection);
  ExpectError(bytes, "duplicate section");
}

TEST(ContentMalformed, MissingFileIsAContentError) {
  try {
    engine::ReadModelFile("/nonexistent/folder/x.model");
    FAIL();
  } catch (const engine::ContentError& e) {
    EXPECT_EQ(e.File(), "/nonexistent/folder/x.model");
    EXPECT_FALSE(e.HasOffset());
  }
}

}  // namespace
