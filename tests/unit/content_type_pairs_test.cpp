// Each content type's writer and reader form a named pair: the writer names its RuntimeReader, the
// section goes out under that reader's tag and version, and what the reader makes of the writer's
// bytes is written back byte for byte. The reader starts from a model without its own part, so a
// reader that skipped its work would leave the part empty and fail here.
#include <gtest/gtest.h>

#include <set>

#include "content_test_model.h"
#include "engine/content/model_reader.h"
#include "tools/pipeline/animation_writer.h"
#include "tools/pipeline/material_writer.h"
#include "tools/pipeline/mesh_writer.h"
#include "tools/pipeline/model_writer.h"
#include "tools/pipeline/skeleton_writer.h"
#include "tools/pipeline/texture_writer.h"

namespace {

// Per pair: what its writer takes from a model (Of), what its reader fills (Into), and the model
// with that part removed.
template <typename Writer>
struct Part;
template <>
struct Part<pipeline::TextureWriter> {
  static engine::ModelData& Of(engine::ModelData& model) { return model; }
  static auto& Into(engine::ModelData& model) { return Of(model); }
  static void Remove(engine::ModelData& model) { model.textures.clear(); }
};
template <>
struct Part<pipeline::MaterialWriter> {
  static engine::ModelData& Of(engine::ModelData& model) { return model; }
  static auto& Into(engine::ModelData& model) { return Of(model); }
  static void Remove(engine::ModelData& model) { model.materials.clear(); }
};
template <>
struct Part<pipeline::SkeletonWriter> {
  static engine::AnimatedModelData& Of(engine::ModelData& model) { return model.skeleton; }
  static auto& Into(engine::ModelData& model) { return Of(model); }
  static void Remove(engine::ModelData& model) {
    std::vector<engine::AnimationData> clips = std::move(model.skeleton.animations);
    model.skeleton = {};
    model.skeleton.animations = std::move(clips);
  }
};
template <>
struct Part<pipeline::MeshWriter> {
  static engine::ModelData& Of(engine::ModelData& model) { return model; }
  static auto& Into(engine::ModelData& model) { return Of(model); }
  static void Remove(engine::ModelData& model) {
    model.vertices.clear();
    model.indices.clear();
    model.parts.clear();
    model.meshes.clear();
    model.boundsMin = model.boundsMax = glm::vec3(0.0f);
  }
};
template <>
struct Part<pipeline::AnimationWriter> {
  static engine::ModelData& Of(engine::ModelData& model) { return model; }
  static engine::AnimatedModelData& Into(engine::ModelData& model) { return model.skeleton; }
  static void Remove(engine::ModelData& model) { model.skeleton.animations.clear(); }
};

template <typename Writer>
class ContentTypePair : public ::testing::Test {};

using Writers =
    ::testing::Types<pipeline::TextureWriter, pipeline::MaterialWriter, pipeline::SkeletonWriter,
                     pipeline::MeshWriter, pipeline::AnimationWriter>;
TYPED_TEST_SUITE(ContentTypePair, Writers);

TYPED_TEST(ContentTypePair, ReaderTurnsWriterBytesBackIntoTheSameSection) {
  using Writer = TypeParam;
  engine::ModelData model = content_test::MakeSampleModel();
  if (model.textures.empty()) FAIL() << "the sample model needs a texture for this test";

  pipeline::ByteWriter first;
  Writer::Write(first, Part<Writer>::Of(model));
  ASSERT_GT(first.Size(), 4u);

  engine::ModelData back = model;
  Part<Writer>::Remove(back);
  const std::string file = "pair.model";
  engine::ByteReader in(first.Bytes().data(), first.Size(), file);
  Writer::RuntimeReader::Read(in, Part<Writer>::Into(back));
  EXPECT_EQ(in.Remaining(), 0u);

  pipeline::ByteWriter second;
  Writer::Write(second, Part<Writer>::Of(back));
  EXPECT_EQ(first.Bytes(), second.Bytes());
}

TYPED_TEST(ContentTypePair, SectionIsWrittenUnderItsReadersTagAndVersion) {
  using Reader = typename TypeParam::RuntimeReader;
  const std::vector<uint8_t> bytes = pipeline::WriteModel(content_test::MakeSampleModel());
  const size_t payload = content_test::FindSection(bytes, Reader::kSection);
  ASSERT_NE(payload, 0u);
  const size_t header = payload - engine::content_format::kSectionHeaderSize;
  EXPECT_EQ(engine::LoadU16(&bytes[header + 4]), Reader::kVersion);
}

TEST(ContentTypePairs, EachReaderHasItsOwnSection) {
  const std::set<uint32_t> tags = {pipeline::TextureWriter::RuntimeReader::kSection,
                                   pipeline::MaterialWriter::RuntimeReader::kSection,
                                   pipeline::SkeletonWriter::RuntimeReader::kSection,
                                   pipeline::MeshWriter::RuntimeReader::kSection,
                                   pipeline::AnimationWriter::RuntimeReader::kSection};
  EXPECT_EQ(tags.size(), 5u);
}

}  // namespace
