// Files the engine writes (screenshots, stats) go through a temporary file and a rename: a write
// that fails leaves the earlier file byte for byte, and a write that succeeds leaves no temporary
// behind. (Compiled content has the same test in content_roundtrip_test.cpp.)
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>

#include "content_test_model.h"
#include "engine/content/image.h"
#include "engine/core/staged_file.h"

namespace {

engine::Image Solid(uint8_t red) {
  engine::Image image;
  image.width = image.height = 4;
  image.rgba.assign(4 * 4 * 4, 255);
  for (size_t i = 0; i < image.rgba.size(); i += 4) image.rgba[i] = red;
  return image;
}

TEST(AtomicWrite, ScreenshotReplacesWholeOrNotAtAll) {
  content_test::TempDir dir;
  const std::string path = dir / "shot.png";
  engine::SavePng(Solid(10), path);
  engine::SavePng(Solid(20), path);
  EXPECT_EQ(engine::LoadPng(path).rgba[0], 20);
  for (const auto& entry : std::filesystem::directory_iterator(dir.Path()))
    EXPECT_EQ(entry.path().filename(), "shot.png") << "left behind: " << entry.path();

  // A folder where the temporary would go makes the write fail; the earlier PNG survives.
  std::filesystem::create_directories(path + ".tmp" + std::to_string(::getpid()));
  try {
    engine::SavePng(Solid(30), path);
    ADD_FAILURE() << "the blocked write succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_EQ(engine::LoadPng(path).rgba[0], 20);
}

TEST(AtomicWrite, WriteIntoAMissingFolderNamesTheFile) {
  content_test::TempDir dir;
  const std::string path = dir / "no/such/folder/stats.json";
  try {
    engine::WriteFileAtomically(path, "{}", 2);
    ADD_FAILURE() << "wrote into a missing folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
