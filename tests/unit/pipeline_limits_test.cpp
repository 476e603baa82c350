// The pipeline's limits on hostile or broken sources, one case per limit: each must give a
// ContentError naming the file and the problem (or, for textures, a loud warning and a checker),
// never a crash. The cases the older pipeline tests already pin down (index past the vertex
// count, NaN keys, node cycles, truncated files) live in pipeline_gltf_cases_test.cpp.
#include <gtest/gtest.h>

#include <fstream>
#include <limits>

#include "content_test_model.h"
#include "engine/content/content_error.h"
#include "engine/content/content_format.h"
#include "engine/content/palette_limit.h"
#include "pipeline_test_gltf.h"
#include "tools/pipeline/model_writer.h"
#include "tools/pipeline/pipeline.h"

namespace {

using nlohmann::json;
using pipeline_test::GltfBuilder;

const std::vector<float> kTriangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};

std::string ErrorOf(GltfBuilder& b, const content_test::TempDir& dir) {
  const std::string path = dir / "bad.gltf";
  b.Write(path);
  try {
    pipeline::CompileModel(path);
  } catch (const engine::ContentError& e) {
    EXPECT_EQ(e.File(), path);
    return e.Problem();
  }
  return "(no error)";
}

void ExpectError(GltfBuilder& b, const content_test::TempDir& dir, const std::string& words) {
  const std::string problem = ErrorOf(b, dir);
  EXPECT_NE(problem.find(words), std::string::npos) << problem;
}

// A one-node scene with a triangle, and one clip animating that node's translation.
void AddAnimatedBox(GltfBuilder& b, int times, int values) {
  int pos = b.Floats(kTriangle, "VEC3");
  b.doc["nodes"] = {{{"name", "Box"}, {"mesh", 0}}};
  b.doc["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", pos}}}}}}}};
  json sampler = {{"input", times}, {"output", values}, {"interpolation", "LINEAR"}};
  json channel = {{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}};
  b.doc["animations"] = {{{"name", "Move"}, {"samplers", {sampler}}, {"channels", {channel}}}};
}

// A skinned triangle on `joints` joints, all vertices on joint 0.
void AddSkinned(GltfBuilder& b, int joints) {
  int pos = b.Floats(kTriangle, "VEC3");
  int idx = b.Add(std::vector<uint16_t>{0, 1, 2}, GltfBuilder::kU16, "SCALAR");
  int j = b.Add(std::vector<uint16_t>(12, 0), GltfBuilder::kU16, "VEC4");
  int w = b.Floats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
  pipeline_test::AddSkinnedScene(b, joints, pos, idx, {{"JOINTS_0", j}, {"WEIGHTS_0", w}});
}

TEST(PipelineLimits, JointsBeyondThePaletteLimitAreRefused) {
  content_test::TempDir dir;
  {
    GltfBuilder b;
    AddSkinned(b, engine::kMaxPaletteBones);  // exactly at the limit: fine
    b.Write(dir / "ok.gltf");
    EXPECT_EQ(pipeline::CompileModel(dir / "ok.gltf").skeleton.BoneCount(),
              size_t(engine::kMaxPaletteBones));
  }
  GltfBuilder b;
  AddSkinned(b, engine::kMaxPaletteBones + 1);
  ExpectError(b, dir, "more than 1024 bones, the palette limit");
}

TEST(PipelineLimits, AbsurdKeyCountsAreRefused) {
  content_test::TempDir dir;
  // Accessors without a buffer view read as zeros, so a huge key count costs nothing in the file.
  GltfBuilder b;
  int values = b.Floats({0, 0, 0, 1, 0, 0}, "VEC3");
  b.doc["accessors"].push_back({{"componentType", GltfBuilder::kFloat},
                                {"count", engine::content_format::kMaxKeysPerTrack + 1},
                                {"type", "SCALAR"}});
  const int times = int(b.doc["accessors"].size()) - 1;
  AddAnimatedBox(b, times, values);
  ExpectError(b, dir, "channel 0 has 4194305 keys, more than the limit of 4194304");
}

TEST(PipelineLimits, AccessorsPastTheirBuffersAreRefused) {
  content_test::TempDir dir;
  {
    GltfBuilder b;  // the accessor's elements run past its buffer view
    const int times = b.Floats({0, 1}, "SCALAR");
    const int values = b.Floats({0, 0, 0, 1, 0, 0}, "VEC3");
    AddAnimatedBox(b, times, values);
    b.doc["accessors"][size_t(times)]["count"] = 40;
    ExpectError(b, dir, "key times reads past the end of buffer view 0");
  }
  {
    GltfBuilder b;  // the buffer view runs past its buffer
    const int times = b.Floats({0, 1}, "SCALAR");
    const int values = b.Floats({0, 0, 0, 1, 0, 0}, "VEC3");
    AddAnimatedBox(b, times, values);
    b.doc["bufferViews"][0]["byteOffset"] = 4096;
    const std::string problem = ErrorOf(b, dir);
    // tinygltf may catch this one itself; either way the error names the range.
    EXPECT_TRUE(problem.find("runs past its buffer") != std::string::npos ||
                problem.find("not a readable glTF file") != std::string::npos)
        << problem;
  }
  {
    GltfBuilder b;  // a hostile element count, refused before anything is allocated
    int pos = b.Floats(kTriangle, "VEC3");
    b.doc["accessors"][0]["count"] = (1 << 24) + 1;
    b.doc["accessors"][0]["type"] = "MAT4";
    b.doc["nodes"] = {{{"mesh", 0}}};
    b.doc["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", pos}}}}}}}};
    ExpectError(b, dir, "has 16 components per element, expected 3");
    b.doc["accessors"][0]["type"] = "VEC3";
    b.doc["accessors"][0].erase("bufferView");
    ExpectError(b, dir, "POSITION has 16777217 elements, more than the limit of 16777216");
  }
}

TEST(PipelineLimits, NonFiniteTransformsAndKeysAreRefused) {
  content_test::TempDir dir;
  {
    GltfBuilder b;  // 1e39 does not fit a float: it would become +Inf
    const int times = b.Floats({0, 1}, "SCALAR");
    const int values = b.Floats({0, 0, 0, 1, 0, 0}, "VEC3");
    AddAnimatedBox(b, times, values);
    b.doc["nodes"][0]["translation"] = {0, 1e39, 0};
    ExpectError(b, dir, "node 0 ('Box') has a transform that is not finite");
  }
  {
    GltfBuilder b;  // a non-finite matrix
    const int times = b.Floats({0, 1}, "SCALAR");
    const int values = b.Floats({0, 0, 0, 1, 0, 0}, "VEC3");
    AddAnimatedBox(b, times, values);
    b.doc["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1e300, 0, 0, 1};
    ExpectError(b, dir, "node 0 ('Box')");
  }
  {
    GltfBuilder b;  // +Inf in the key values (NaN is covered in pipeline_gltf_cases_test)
    const float inf = std::numeric_limits<float>::infinity();
    const int times = b.Floats({0, 1}, "SCALAR");
    const int values = b.Floats({0, 0, 0, inf, 0, 0}, "VEC3");
    AddAnimatedBox(b, times, values);
    ExpectError(b, dir, "key values holds a value that is not finite");
  }
  {
    GltfBuilder b;  // NaN in an inverse bind matrix
    AddSkinned(b, 2);
    std::vector<float> bad(32, 0.0f);
    bad[5] = std::numeric_limits<float>::quiet_NaN();
    b.doc["skins"][0]["inverseBindMatrices"] = b.Floats(bad, "MAT4");
    ExpectError(b, dir, "inverseBindMatrices holds a value that is not finite");
  }
}

// Values that are finite in the source but overflow once the pipeline works on them: every one
// either compiles to a model the writer accepts, with finite vertices, or is refused here with a
// ContentError naming the source. None may reach the writer unwritable.
TEST(PipelineLimits, HugeFiniteValuesNeverReachTheWriterUnwritable) {
  content_test::TempDir dir;
  const auto compileAndWrite = [&](GltfBuilder& b) {
    const std::string path = dir / "huge.gltf";
    b.Write(path);
    engine::ModelData model = pipeline::CompileModel(path);
    EXPECT_NO_THROW(pipeline::WriteModel(model));
    return model;
  };
  const auto rigidTriangle = [](GltfBuilder& b, const std::vector<float>& positions,
                                const json& extra) {
    json attributes = extra;
    attributes["POSITION"] = b.Floats(positions, "VEC3");
    b.doc["nodes"] = {{{"name", "Box"}, {"mesh", 0}}};
    b.doc["meshes"] = {{{"primitives", {{{"attributes", attributes}}}}}};
  };
  {
    GltfBuilder b;  // positions 6e38 apart: no 16-bit range spans them
    rigidTriangle(b, {3e38f, 0, 0, -3e38f, 0, 0, 0, 1, 0}, json::object());
    ExpectError(b, dir, "vertex positions span more than a float can hold");
  }
  {
    GltfBuilder b;  // texture coordinates 6e38 apart
    json uv = {{"TEXCOORD_0", b.Floats({3e38f, 0, -3e38f, 0, 0, 1}, "VEC2")}};
    rigidTriangle(b, kTriangle, uv);
    ExpectError(b, dir, "texture coordinates span more than a float can hold");
  }
  {
    GltfBuilder b;  // no normals, and edges whose cross product overflows a float
    rigidTriangle(b, {0, 0, 0, 1e30f, 0, 0, 0, 1e30f, 0}, json::object());
    const engine::ModelData model = compileAndWrite(b);
    for (const engine::SkinnedVertex& v : model.vertices) {
      EXPECT_NEAR(v.normal.z, 1.0f, 1e-6f);
    }
  }
  {
    GltfBuilder b;  // a node scale that carries the bind-pose bounds past a float
    rigidTriangle(b, {0, 0, 0, 1e20f, 0, 0, 0, 1e20f, 0}, json::object());
    b.doc["nodes"][0]["scale"] = {1e20f, 1e20f, 1e20f};
    ExpectError(b, dir, "bind pose places vertices beyond what a float can hold");
  }
  {
    GltfBuilder b;  // two weights whose sum overflows a float: they still normalise to halves
    int pos = b.Floats(kTriangle, "VEC3");
    int idx = b.Add(std::vector<uint16_t>{0, 1, 2}, GltfBuilder::kU16, "SCALAR");
    int j =
        b.Add(std::vector<uint16_t>{0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0}, GltfBuilder::kU16, "VEC4");
    std::vector<float> weights;
    for (int v = 0; v < 3; ++v) weights.insert(weights.end(), {3e38f, 3e38f, 0, 0});
    int w = b.Floats(weights, "VEC4");
    pipeline_test::AddSkinnedScene(b, 2, pos, idx, {{"JOINTS_0", j}, {"WEIGHTS_0", w}});
    const engine::ModelData model = compileAndWrite(b);
    for (const engine::SkinnedVertex& v : model.vertices) {
      EXPECT_FLOAT_EQ(v.weights[0], 0.5f);
      EXPECT_FLOAT_EQ(v.weights[1], 0.5f);
    }
  }
}

// Key reduction checks a clip by posing it at 60 Hz, so a hostile clip hours long would stall
// the compile: past the bound on one model's checks the clip keeps every key, with a warning.
TEST(PipelineLimits, ClipsTooLongToCheckKeepEveryKeyWithAWarning) {
  content_test::TempDir dir;
  for (const float last : {2.0f, 20000.0f}) {
    GltfBuilder b;  // three keys on a line: the middle one is reproduced, so reduction drops it
    const int times = b.Floats({0, last / 2, last}, "SCALAR");
    const int values = b.Floats({0, 0, 0, 1, 0, 0, 2, 0, 0}, "VEC3");
    AddAnimatedBox(b, times, values);
    const std::string path = dir / "long.gltf";
    b.Write(path);
    std::vector<std::string> warnings;
    const engine::ModelData model = pipeline::CompileModel(path, &warnings);
    ASSERT_EQ(model.skeleton.Animations().size(), 1u);
    size_t keys = 0;
    for (const engine::AnimationTrack& track : model.skeleton.Animations()[0].tracks)
      keys += track.keyCount;
    bool warned = false;
    for (const std::string& w : warnings)
      warned |= w.find("clip 'Move' keeps every key") != std::string::npos;
    EXPECT_EQ(warned, last > 1000.0f) << last;
    EXPECT_EQ(keys, last > 1000.0f ? 3u : 2u) << last;
  }
}

// A clip whose keys all sit at time 0 is a single pose: kept, with duration 0, and a warning that
// names it (X files ship bind-pose clips like that).
TEST(PipelineLimits, ZeroLengthClipsBecomeStillPosesWithAWarning) {
  content_test::TempDir dir;
  for (const std::vector<float>& keyTimes : {std::vector<float>{0}, std::vector<float>{0, 0}}) {
    GltfBuilder b;
    const int times = b.Floats(keyTimes, "SCALAR");
    std::vector<float> values;
    for (size_t k = 0; k < keyTimes.size(); ++k) values.insert(values.end(), {float(k), 0, 0});
    AddAnimatedBox(b, times, b.Floats(values, "VEC3"));
    const std::string path = dir / "pose.gltf";
    b.Write(path);
    std::vector<std::string> warnings;
    const engine::ModelData model = pipeline::CompileModel(path, &warnings);
    ASSERT_EQ(model.skeleton.Animations().size(), 1u);
    EXPECT_EQ(model.skeleton.Animations()[0].duration, 0.0f);
    bool warned = false;
    for (const std::string& w : warnings)
      warned |= w.find("clip 'Move' has zero length") != std::string::npos;
    EXPECT_TRUE(warned) << keyTimes.size() << " keys at time 0 gave no warning";
  }
}

TEST(PipelineLimits, SkinJointsOutsideTheSceneAreRefused) {
  content_test::TempDir dir;
  GltfBuilder b;
  AddSkinned(b, 2);
  // Node 3 sits outside the scene's node tree; make it the skin's second joint.
  b.doc["nodes"].push_back({{"name", "Stray"}});
  b.doc["skins"][0]["joints"] = {0, 3};
  ExpectError(b, dir, "skin joint 'Stray' is not in the scene");
}

// A textured triangle whose base colour image is `image` (a glTF image object).
void AddTexturedTriangle(GltfBuilder& b, const json& image) {
  int pos = b.Floats(kTriangle, "VEC3");
  int uv = b.Floats({0, 0, 1, 0, 0, 1}, "VEC2");
  b.doc["nodes"] = {{{"name", "Box"}, {"mesh", 0}}};
  b.doc["meshes"] = {
      {{"primitives",
        {{{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", uv}}}, {"material", 0}}}}}};
  b.doc["materials"] = {
      {{"name", "Painted"}, {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  b.doc["textures"] = {{{"source", 0}}};
  b.doc["images"] = {image};
}

void ExpectChecker(const engine::ModelData& model, const std::vector<std::string>& warnings,
                   const std::string& words) {
  bool warned = false;
  for (const std::string& w : warnings) warned |= w.find(words) != std::string::npos;
  EXPECT_TRUE(warned) << "no warning mentioning '" << words << "'";
  ASSERT_EQ(model.textures.size(), 1u);
  ASSERT_EQ(model.materials.size(), 1u);
  EXPECT_EQ(model.materials[0].texture, 0);
  const engine::TextureData& t = model.textures[0];
  EXPECT_EQ(t.name.rfind("missing: ", 0), 0u) << t.name;
  ASSERT_EQ(t.rgba.size(), size_t(t.width) * t.height * 4);
  ASSERT_GE(t.width, 16u);
  // Magenta at the origin, black one cell across: a pattern no one authors by accident.
  EXPECT_EQ(t.rgba[0], 255);
  EXPECT_EQ(t.rgba[1], 0);
  EXPECT_EQ(t.rgba[2], 255);
  const size_t across = size_t(t.width / 8) * 4;
  EXPECT_EQ(t.rgba[across], 0);
  EXPECT_EQ(t.rgba[across + 2], 0);
}

TEST(PipelineLimits, MissingTextureWarnsAndShowsAChecker) {
  content_test::TempDir dir;
  GltfBuilder b;
  AddTexturedTriangle(b, {{"uri", "textures/lost.png"}});
  b.Write(dir / "model.gltf");
  std::vector<std::string> warnings;
  engine::ModelData model = pipeline::CompileModel(dir / "model.gltf", &warnings);
  ExpectChecker(model, warnings,
                "file 'textures/lost.png') is missing or cannot be decoded; a checker texture");
}

TEST(PipelineLimits, UndecodableTextureWarnsAndShowsAChecker) {
  content_test::TempDir dir;
  GltfBuilder b;
  AddTexturedTriangle(b, {{"uri", "broken.png"}});
  std::ofstream(dir / "broken.png", std::ios::binary) << "\x89PNG\r\n\x1a\n this is not a PNG";
  b.Write(dir / "model.gltf");
  std::vector<std::string> warnings;
  engine::ModelData model = pipeline::CompileModel(dir / "model.gltf", &warnings);
  ExpectChecker(model, warnings, "file 'broken.png') is missing or cannot be decoded");
  bool reason = false;
  for (const std::string& w : warnings)
    reason |= w.find("cannot be decoded: ") != std::string::npos;
  EXPECT_TRUE(reason) << "the decoder's reason is missing from the warnings";
}

TEST(PipelineLimits, CompileFromMemoryMatchesTheFileAndRefusesExternalFiles) {
  const std::string path = std::string(WALKER_SOURCE_DIR) + "/tests/data/three_joint.gltf";
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(text.empty());
  const auto* bytes = reinterpret_cast<const uint8_t*>(text.data());
  engine::ModelData fromFile = pipeline::CompileModel(path);
  engine::ModelData fromMemory = pipeline::CompileModelFromMemory(bytes, text.size(), "mem.gltf");
  EXPECT_EQ(fromMemory.vertices.size(), fromFile.vertices.size());
  EXPECT_EQ(fromMemory.indices, fromFile.indices);
  EXPECT_EQ(engine::ToVector(fromMemory.skeleton.BoneNames()),
            engine::ToVector(fromFile.skeleton.BoneNames()));

  // The same document with its buffer moved out to a file: refused in memory, by name.
  GltfBuilder b;
  const int times = b.Floats({0, 1}, "SCALAR");
  const int values = b.Floats({0, 0, 0, 1, 0, 0}, "VEC3");
  AddAnimatedBox(b, times, values);
  content_test::TempDir dir;
  b.Write(dir / "x.gltf");
  json doc = json::parse(std::ifstream(dir / "x.gltf"));
  doc["buffers"][0]["uri"] = "/etc/hostname";
  const std::string external = doc.dump();
  try {
    pipeline::CompileModelFromMemory(reinterpret_cast<const uint8_t*>(external.data()),
                                     external.size(), "mem.gltf");
    ADD_FAILURE() << "an external buffer was read from memory input";
  } catch (const engine::ContentError& e) {
    EXPECT_EQ(e.File(), "mem.gltf");
    EXPECT_NE(e.Problem().find("not a readable glTF file"), std::string::npos) << e.what();
  }
}

}  // namespace

namespace {

// tinygltf's own warnings arrive one line each, marked as the reader's, so that contentc prints
// each as "FILE: warning: glTF reader: ..." beside the pipeline's.
TEST(PipelineMessages, TinyGltfWarningsAreOneLineEach) {
  content_test::TempDir dir;
  GltfBuilder b;
  AddTexturedTriangle(b, {{"uri", "textures/lost.png"}});
  b.Write(dir / "model.gltf");
  std::vector<std::string> warnings;
  pipeline::CompileModel(dir / "model.gltf", &warnings);
  size_t fromReader = 0;
  for (const std::string& w : warnings) {
    EXPECT_EQ(w.find('\n'), std::string::npos) << w;
    EXPECT_FALSE(w.empty());
    if (w.rfind("glTF reader: ", 0) == 0) ++fromReader;
  }
  EXPECT_GE(fromReader, 1u) << "tinygltf warns about the missing external image";
}

TEST(PipelineMessages, NothingDrawableWarns) {
  content_test::TempDir dir;
  GltfBuilder b;
  AddAnimatedBox(b, b.Floats({0, 1}, "SCALAR"), b.Floats({0, 0, 0, 1, 0, 0}, "VEC3"));
  b.doc.erase("meshes");
  for (json& node : b.doc["nodes"]) node.erase("mesh");
  b.Write(dir / "empty.gltf");
  std::vector<std::string> warnings;
  pipeline::CompileModel(dir / "empty.gltf", &warnings);
  bool warned = false;
  for (const std::string& w : warnings) warned |= w.find("nothing to draw") != std::string::npos;
  EXPECT_TRUE(warned);

  // A model with a triangle gets no such warning.
  GltfBuilder drawable;
  AddAnimatedBox(drawable, drawable.Floats({0, 1}, "SCALAR"),
                 drawable.Floats({0, 0, 0, 1, 0, 0}, "VEC3"));
  drawable.Write(dir / "box.gltf");
  warnings.clear();
  pipeline::CompileModel(dir / "box.gltf", &warnings);
  for (const std::string& w : warnings) EXPECT_EQ(w.find("nothing to draw"), std::string::npos);
}

TEST(PipelineMessages, IndexAccessorWithoutABufferViewIsUnsupported) {
  content_test::TempDir dir;
  GltfBuilder b;
  AddTexturedTriangle(b, {{"uri", "lost.png"}});
  json& primitive = b.doc["meshes"][0]["primitives"][0];
  primitive["indices"] = b.Add(std::vector<uint16_t>{0, 1, 2}, GltfBuilder::kU16, "SCALAR");
  b.doc["accessors"].back().erase("bufferView");
  const std::string problem = ErrorOf(b, dir);
  EXPECT_NE(problem.find("index accessor (2) without a buffer view"), std::string::npos) << problem;
  EXPECT_NE(problem.find("valid glTF"), std::string::npos) << problem;
  EXPECT_NE(problem.find("unsupported"), std::string::npos) << problem;
}

}  // namespace
