// Broken X and FBX input through the Assimp importer: truncated files, flipped bytes, junk and
// empty files must each give a ContentError naming the file, never a crash.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "content_test_model.h"
#include "engine/content/content_error.h"
#include "tools/pipeline/pipeline.h"

namespace {

const std::string kModels = "/usr/share/assimp/models/";

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Compiles `bytes` saved as `path`; true when it compiled, false for a ContentError that names
// the file. Anything else (another exception, a crash) fails the test.
bool Compiles(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
  try {
    pipeline::CompileModel(path);
    return true;
  } catch (const engine::ContentError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    return false;
  }
}

class AssimpMalformed : public ::testing::TestWithParam<const char*> {};

TEST_P(AssimpMalformed, TruncatedFilesAreErrors) {
  const std::string source = kModels + GetParam();
  const std::string good = ReadAll(source);
  if (good.empty()) GTEST_SKIP() << "Assimp test model " << source << " not found";
  content_test::TempDir dir;
  const std::string path = dir / ("cut" + std::filesystem::path(source).extension().string());
  for (size_t size :
       {size_t(0), size_t(4), size_t(16), size_t(64), good.size() / 3, good.size() / 2}) {
    EXPECT_FALSE(Compiles(path, good.substr(0, size))) << "size " << size;
  }
}

TEST_P(AssimpMalformed, FlippedBytesNeverCrash) {
  const std::string source = kModels + GetParam();
  const std::string good = ReadAll(source);
  if (good.empty()) GTEST_SKIP() << "Assimp test model " << source << " not found";
  content_test::TempDir dir;
  const std::string path = dir / ("flipped" + std::filesystem::path(source).extension().string());
  ASSERT_TRUE(Compiles(path, good));
  // Spread the flips over the file, headers included; each result must be a model or an error.
  const size_t step = std::max<size_t>(1, good.size() / 40);
  size_t refused = 0, tried = 0;
  for (size_t at = 0; at < good.size(); at += step) {
    std::string bytes = good;
    bytes[at] = char(bytes[at] ^ 0x5A);
    ++tried;
    if (!Compiles(path, bytes)) ++refused;
  }
  EXPECT_GT(refused, 0u);
  EXPECT_GT(tried, 20u);
}

INSTANTIATE_TEST_SUITE_P(TestModels, AssimpMalformed,
                         ::testing::Values("X/Testwuson.X", "FBX/huesitos.fbx"),
                         [](const auto& info) {
                           return std::filesystem::path(info.param).stem().string();
                         });

TEST(AssimpMalformedInput, JunkAndMissingFilesAreErrors) {
  content_test::TempDir dir;
  EXPECT_FALSE(Compiles(dir / "empty.x", ""));
  EXPECT_FALSE(Compiles(dir / "junk.x", "xof 0303txt 0032\nFrame { Mesh { 3; 1.0; } } }}}"));
  EXPECT_FALSE(Compiles(dir / "junk.fbx", std::string("Kaydara FBX Binary  \0\x1a\0", 23) +
                                              std::string(200, '\xff')));
  EXPECT_FALSE(Compiles(dir / "text.fbx", "; FBX 7.4.0 project file\nObjects: { Model: 1 {"));
  EXPECT_FALSE(Compiles(dir / "junk.dae", "<COLLADA><library_geometries>"));
  try {
    pipeline::CompileModel(dir / "missing.fbx");
    ADD_FAILURE() << "a missing file compiled";
  } catch (const engine::ContentError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos) << e.what();
  }
}

}  // namespace

namespace {

// Assimp quotes the text it cannot convert, which on hostile input can be most of the file; the
// message is cut to a readable length.
TEST(AssimpMalformedInput, LongParserMessagesAreCut) {
  content_test::TempDir dir;
  const std::string path = dir / "long.fbx";
  std::ofstream(path, std::ios::binary)
      << "; FBX 7.4.0 project file\nFBXHeaderExtension: { FBXVersion: 7400 }\n"
         "Objects: {\nModel: \"" +
             std::string(100000, 'm') + "\", \"Null\" {\n}\n}\n";
  try {
    pipeline::CompileModel(path);
    ADD_FAILURE() << "compiled";
  } catch (const engine::ContentError& e) {
    EXPECT_EQ(e.File(), path);
    EXPECT_LT(e.Problem().size(), 500u);
    EXPECT_NE(e.Problem().find("more characters)"), std::string::npos) << e.Problem();
  }
}

}  // namespace
