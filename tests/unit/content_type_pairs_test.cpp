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

// Per pair: what its writer takes from a model (Of), and ReadBack, which removes that part from a
// model and runs the pair's reader to fill it again. The skeleton's and the clips' readers fill
// the editable form, which is then built into the read-only runtime model as the model reader does.
template <typename Writer>
struct Part;
template <typename Writer>
void ReadModelPart(engine::ByteReader& in, engine::ModelData& model) {
  Writer::RuntimeReader::Read(in, model);
}
template <>
struct Part<pipeline::TextureWriter> {
  static const engine::ModelData& Of(const engine::ModelData& model) { return model; }
  static void ReadBack(engine::ByteReader& in, engine::ModelData& model) {
    model.textures.clear();
    ReadModelPart<pipeline::TextureWriter>(in, model);
  }
};
template <>
struct Part<pipeline::MaterialWriter> {
  static const engine::ModelData& Of(const engine::ModelData& model) { return model; }
  static void ReadBack(engine::ByteReader& in, engine::ModelData& model) {
    model.materials.clear();
    ReadModelPart<pipeline::MaterialWriter>(in, model);
  }
};
template <>
struct Part<pipeline::SkeletonWriter> {
  static const engine::AnimatedModelData& Of(const engine::ModelData& model) {
    return model.skeleton;
  }
  static void ReadBack(engine::ByteReader& in, engine::ModelData& model) {
    engine::RawAnimatedModel raw;
    raw.animations = model.skeleton.ToRaw().animations;
    pipeline::SkeletonWriter::RuntimeReader::Read(in, raw);
    model.skeleton = engine::AnimatedModelData::Build(std::move(raw), "pair.model");
  }
};
template <>
struct Part<pipeline::MeshWriter> {
  static const engine::ModelData& Of(const engine::ModelData& model) { return model; }
  static void ReadBack(engine::ByteReader& in, engine::ModelData& model) {
    model.vertices.clear();
    model.indices.clear();
    model.parts.clear();
    model.meshes.clear();
    model.boundsMin = model.boundsMax = glm::vec3(0.0f);
    ReadModelPart<pipeline::MeshWriter>(in, model);
  }
};
template <>
struct Part<pipeline::AnimationWriter> {
  static const engine::ModelData& Of(const engine::ModelData& model) { return model; }
  static void ReadBack(engine::ByteReader& in, engine::ModelData& model) {
    engine::RawAnimatedModel raw = model.skeleton.ToRaw();
    raw.animations.clear();
    pipeline::AnimationWriter::RuntimeReader::Read(in, raw);
    model.skeleton = engine::AnimatedModelData::Build(std::move(raw), "pair.model");
  }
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
  const std::string file = "pair.model";
  engine::ByteReader in(first.Bytes().data(), first.Size(), file);
  Part<Writer>::ReadBack(in, back);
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
