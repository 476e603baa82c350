// The type writers and readers agree: a model written and read back is equal field by field.
#include <gtest/gtest.h>

#include "content_test_model.h"
#include "engine/content/content_format.h"
#include "engine/content/model_reader.h"
#include "tools/pipeline/model_writer.h"

namespace {

using content_test::ExpectSameModel;
using content_test::MakeSampleModel;

TEST(ContentRoundTrip, SampleModelReadsBackEqual) {
  engine::ModelData model = MakeSampleModel();
  std::vector<uint8_t> bytes = pipeline::WriteModel(model);
  engine::ModelData back = engine::ReadModel(bytes.data(), bytes.size(), "sample.model");
  ExpectSameModel(model, back);
}

TEST(ContentRoundTrip, EmptyModelReadsBackEqual) {
  engine::ModelData model;
  std::vector<uint8_t> bytes = pipeline::WriteModel(model);
  engine::ModelData back = engine::ReadModel(bytes.data(), bytes.size(), "empty.model");
  ExpectSameModel(model, back);
}

TEST(ContentRoundTrip, HeaderCarriesMagicVersionsAndByteOrder) {
  std::vector<uint8_t> bytes = pipeline::WriteModel(MakeSampleModel());
  namespace cf = engine::content_format;
  ASSERT_GE(bytes.size(), cf::kHeaderSize);
  EXPECT_EQ(0, std::memcmp(bytes.data(), "WKCF", 4));
  EXPECT_EQ(engine::LoadU16(&bytes[4]), cf::kFormatVersion);
  EXPECT_EQ(bytes[6], 0xFF);  // 0xFEFF little-endian
  EXPECT_EQ(bytes[7], 0xFE);
  EXPECT_EQ(engine::LoadU32(&bytes[8]), cf::kModelType);
  EXPECT_EQ(engine::LoadU16(&bytes[14]), 5u);
  for (uint32_t tag : {cf::kMeshSection, cf::kMaterialSection, cf::kTextureSection,
                       cf::kSkeletonSection, cf::kAnimationSection}) {
    EXPECT_NE(content_test::FindSection(bytes, tag), 0u)
        << engine::LoadU32(reinterpret_cast<const uint8_t*>(&tag));
  }
}

TEST(ContentRoundTrip, AtomicWriteReplacesAndLeavesNoTemporary) {
  content_test::TempDir dir;
  const std::string path = dir / "sub/model.model";
  std::vector<uint8_t> first = pipeline::WriteModel(MakeSampleModel());
  pipeline::WriteModelFile(first, path);
  engine::ModelData empty;
  pipeline::WriteModelFile(pipeline::WriteModel(empty), path);
  engine::ModelData back = engine::ReadModelFile(path);
  EXPECT_TRUE(back.vertices.empty());
  size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.Path() / "sub")) {
    ++files;
    EXPECT_EQ(entry.path().filename(), "model.model");
  }
  EXPECT_EQ(files, 1u);
}

TEST(ContentRoundTrip, AtomicWriteFailureKeepsTheOldFile) {
  content_test::TempDir dir;
  const std::string path = dir / "model.model";
  std::vector<uint8_t> good = pipeline::WriteModel(MakeSampleModel());
  pipeline::WriteModelFile(good, path);
  // A folder where the temporary file would go makes the write fail.
  std::filesystem::create_directories(path + ".tmp" + std::to_string(::getpid()));
  EXPECT_THROW(pipeline::WriteModelFile({1, 2, 3}, path), engine::ContentError);
  EXPECT_EQ(engine::ReadModelFile(path).vertices.size(), MakeSampleModel().vertices.size());
}

}  // namespace
