// The Assimp importer's child process: a crash, a hang or runaway allocation in the child must
// come back as a ContentError naming the file, never take the test process down; answers larger
// than a pipe's buffer must arrive whole; and a scene imported in the child must be exactly the
// scene imported in this process.

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "content_test_model.h"
#include "engine/content/content_error.h"
#include "tools/pipeline/animated_model_processor.h"
#include "tools/pipeline/assimp_importer.h"
#include "tools/pipeline/isolated_import.h"
#include "tools/pipeline/model_writer.h"
#include "tools/pipeline/pipeline.h"
#include "tools/pipeline/raw_scene_codec.h"

namespace {

const std::string kModels = "/usr/share/assimp/models/";
const std::string kFile = "hostile.x";

// Runs `work` in the child and returns the ContentError it turned into.
engine::ContentError Refusal(const std::function<std::vector<uint8_t>()>& work,
                             pipeline::ChildLimits limits = {}) {
  try {
    pipeline::RunInChildProcess(kFile, limits, work);
  } catch (const engine::ContentError& e) {
    return e;
  }
  ADD_FAILURE() << "the child's work did not fail";
  return engine::ContentError("", "");
}

TEST(IsolatedImport, CrashesInTheChildAreErrors) {
  for (int signal : {SIGSEGV, SIGABRT, SIGBUS}) {
    const engine::ContentError e = Refusal([signal]() -> std::vector<uint8_t> {
      std::raise(signal);
      return {};
    });
    EXPECT_EQ(e.File(), kFile);
    // Under AddressSanitizer a SIGSEGV is reported by the sanitizer, which exits instead.
    EXPECT_TRUE(e.Problem().find("crashed on this file") != std::string::npos ||
                e.Problem().find("stopped without an answer") != std::string::npos)
        << e.what();
    EXPECT_NE(e.Problem().find("refused"), std::string::npos) << e.what();
  }
}

TEST(IsolatedImport, AHangIsStoppedAtTheTimeLimit) {
  pipeline::ChildLimits limits;
  limits.seconds = 0.5;
  const auto start = std::chrono::steady_clock::now();
  const engine::ContentError e = Refusal(
      []() -> std::vector<uint8_t> {
        for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
      },
      limits);
  EXPECT_EQ(e.File(), kFile);
  EXPECT_NE(e.Problem().find("still reading the file after 0.5 s"), std::string::npos) << e.what();
  // Not a timing test: only that the hang did not run on for the default minute.
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(30));
}

TEST(IsolatedImport, RunawayAllocationHitsTheMemoryLimit) {
  if (!pipeline::ChildMemoryLimitApplies())
    GTEST_SKIP() << "the address-space limit does not apply under AddressSanitizer";
  pipeline::ChildLimits limits;
  limits.memoryBytes = uint64_t(256) << 20;
  const engine::ContentError e = Refusal(
      []() -> std::vector<uint8_t> {
        std::vector<std::vector<uint8_t>> hoard;
        for (;;) hoard.emplace_back(size_t(16) << 20, uint8_t(1));
      },
      limits);
  EXPECT_EQ(e.File(), kFile);
  EXPECT_NE(e.Problem().find("256 MiB memory limit"), std::string::npos) << e.what();
}

TEST(IsolatedImport, ErrorsAndLargeAnswersCrossWhole) {
  const engine::ContentError e =
      Refusal([]() -> std::vector<uint8_t> { throw engine::ContentError("a.dae", "bad node"); });
  EXPECT_EQ(e.File(), "a.dae");
  EXPECT_EQ(e.Problem(), "bad node");

  std::vector<uint8_t> big(size_t(5) << 20);
  for (size_t i = 0; i < big.size(); ++i) big[i] = uint8_t(i * 2654435761u >> 24);
  EXPECT_EQ(pipeline::RunInChildProcess(kFile, {}, [&] { return big; }), big);
}

// A binary .x file is not text, so the nesting guard passes it; 200,000 nested frames overflow
// Assimp's recursive frame reader, which only the child process feels.
TEST(IsolatedImport, DeepBinaryXCrashesOnlyTheChild) {
  std::string bytes = "xof 0303bin 0032";
  auto token = [&](uint16_t t) { bytes.append(reinterpret_cast<const char*>(&t), 2); };
  auto name = [&](const std::string& n) {
    token(1);  // TOKEN_NAME, then a u32 length and the characters
    const uint32_t length = uint32_t(n.size());
    bytes.append(reinterpret_cast<const char*>(&length), 4);
    bytes += n;
  };
  const int depth = 200000;
  for (int i = 0; i < depth; ++i) name("Frame"), name("f"), token(10);  // 10: '{'
  for (int i = 0; i < depth; ++i) token(11);                            // 11: '}'
  content_test::TempDir dir;
  const std::string path = dir / "deep_binary.x";
  std::ofstream(path, std::ios::binary) << bytes;
  try {
    pipeline::CompileModel(path);
    ADD_FAILURE() << "compiled";
  } catch (const engine::ContentError& e) {
    EXPECT_EQ(e.File(), path);
    EXPECT_NE(e.Problem().find("the file is refused"), std::string::npos) << e.what();
  }
}

// Two crashes of Debian's Assimp found by the fuzz target's structure-aware seeds: a Collada
// float_array whose count says 0 but which holds values (SIGSEGV), and a .x frame name of 64 KiB
// (a fixed-size buffer overrun, stopped by the C library's fortify check). Both are refused.
TEST(IsolatedImport, AssimpCrashesFoundByFuzzingAreRefused) {
  content_test::TempDir dir;
  const std::string dae = dir / "count_zero.dae";
  std::ofstream(dae, std::ios::binary) << R"(<?xml version="1.0"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<library_geometries><geometry id="g"><mesh>
<source id="p"><float_array id="pa" count="0">0 0 0 1 0 0 0 1 0</float_array>
<technique_common><accessor source="#pa" count="3" stride="3"><param name="X" type="float"/>
<param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
<vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
<triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
</mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#g"/></node>
</visual_scene></library_visual_scenes><scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";
  const std::string x = dir / "long_name.x";
  std::ofstream(x, std::ios::binary)
      << "xof 0303txt 0032\nFrame " + std::string(65536, 'n') +
             " {\nMesh {\n3;\n0.0;0.0;0.0;,\n1.0;0.0;0.0;,\n0.0;1.0;0.0;;\n1;\n3;0,1,2;;\n}\n}\n";
  for (const std::string& path : {dae, x}) {
    try {
      pipeline::CompileModel(path);
      ADD_FAILURE() << path << " compiled";
    } catch (const engine::ContentError& e) {
      EXPECT_EQ(e.File(), path);
      EXPECT_NE(e.Problem().find("the file is refused"), std::string::npos) << e.what();
    }
  }
}

class IsolatedAssimp : public ::testing::TestWithParam<const char*> {};

TEST_P(IsolatedAssimp, ChildSceneEqualsInProcessScene) {
  const std::string path = kModels + GetParam();
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not found";
  pipeline::AssimpImportOptions inProcess;
  inProcess.isolate = false;
  const pipeline::RawScene directScene = pipeline::ImportWithAssimp(path, inProcess);
  const pipeline::RawScene isolatedScene = pipeline::ImportWithAssimp(path);
  const std::vector<uint8_t> direct = pipeline::EncodeRawScene(directScene);
  EXPECT_GT(direct.size(), 1000u);
  EXPECT_EQ(direct, pipeline::EncodeRawScene(isolatedScene));
  // The compiled files match too, so no field was lost on the way (the codec on both sides
  // above could drop one symmetrically).
  EXPECT_EQ(pipeline::WriteModel(pipeline::AnimatedModelProcessor(directScene).Process()),
            pipeline::WriteModel(pipeline::AnimatedModelProcessor(isolatedScene).Process()));
  EXPECT_EQ(isolatedScene.warnings, directScene.warnings);
  EXPECT_EQ(isolatedScene.nodes.size(), directScene.nodes.size());
  // Every truncation of the answer is refused by the decoder, never over-read.
  for (size_t size : {size_t(0), size_t(7), direct.size() / 2, direct.size() - 1}) {
    EXPECT_THROW(pipeline::DecodeRawScene(direct.data(), size, path), engine::ContentError);
  }
}

INSTANTIATE_TEST_SUITE_P(TestModels, IsolatedAssimp,
                         ::testing::Values("X/BCN_Epileptic.X", "X/Testwuson.X",
                                           "FBX/animation_with_skeleton.fbx", "FBX/huesitos.fbx",
                                           "Collada/teapot_instancenodes.DAE"),
                         [](const auto& info) {
                           return std::filesystem::path(info.param).stem().string();
                         });

}  // namespace
