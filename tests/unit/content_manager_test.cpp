// ContentManager: name normalisation, caching of one instance per name, Unload, and errors.
#include <gtest/gtest.h>

#include "content_test_model.h"
#include "engine/content/content_manager.h"
#include "tools/pipeline/model_writer.h"

namespace {

using engine::ContentManager;

TEST(ContentManagerNames, NormalisesSlashesDotsAndExtension) {
  EXPECT_EQ(ContentManager::NormalizeName("hero", ".model"), "hero");
  EXPECT_EQ(ContentManager::NormalizeName("hero.model", ".model"), "hero");
  EXPECT_EQ(ContentManager::NormalizeName("./chars\\hero.model", ".model"), "chars/hero");
  EXPECT_EQ(ContentManager::NormalizeName("chars//./hero", ".model"), "chars/hero");
  EXPECT_EQ(ContentManager::NormalizeName("hero.glb", ".model"), "hero.glb");
  EXPECT_THROW(ContentManager::NormalizeName("./", ".model"), engine::ContentError);
}

TEST(ContentManager, SameNameGivesSameInstanceUntilUnload) {
  content_test::TempDir dir;
  pipeline::WriteModelFile(pipeline::WriteModel(content_test::MakeSampleModel()),
                           dir / "chars/hero.model");
  ContentManager content(dir.Path().string() + "/");
  auto first = content.Load<engine::ModelData>("chars/hero");
  auto second = content.Load<engine::ModelData>("./chars\\hero.model");
  EXPECT_EQ(first.get(), second.get());
  EXPECT_EQ(content.LoadedCount(), 1u);
  EXPECT_EQ(engine::ToVector(first->skeleton.BoneNames()),
            engine::ToVector(content_test::MakeSampleModel().skeleton.BoneNames()));
  content.Unload();
  EXPECT_EQ(content.LoadedCount(), 0u);
  auto third = content.Load<engine::ModelData>("chars/hero");
  EXPECT_NE(first.get(), third.get());  // `first` is still alive, so a new instance was read
  EXPECT_EQ(first->vertices.size(), third->vertices.size());
}

TEST(ContentManager, MissingFileNamesThePath) {
  content_test::TempDir dir;
  ContentManager content(dir.Path().string());
  try {
    content.Load<engine::ModelData>("nothing/here");
    FAIL() << "expected a ContentError";
  } catch (const engine::ContentError& e) {
    EXPECT_NE(e.File().find("nothing/here.model"), std::string::npos) << e.what();
  }
  EXPECT_EQ(content.LoadedCount(), 0u);
}

TEST(ContentManager, CorruptFileRaisesContentErrorAndIsNotCached) {
  content_test::TempDir dir;
  std::vector<uint8_t> bytes = pipeline::WriteModel(content_test::MakeSampleModel());
  bytes[bytes.size() / 2] ^= 0x40;
  pipeline::WriteModelFile(bytes, dir / "bad.model");
  ContentManager content(dir.Path().string());
  EXPECT_THROW(content.Load<engine::ModelData>("bad"), engine::ContentError);
  EXPECT_EQ(content.LoadedCount(), 0u);
}

}  // namespace
