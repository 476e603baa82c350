// Hostile structure: files nested far deeper than any real asset must be refused by the nesting
// guard with a message naming the file, the depth and the limit, before tinygltf or Assimp can
// overflow the stack on them; files just under the limit must still compile. Every hostile file
// is generated here, none is committed.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "content_test_model.h"
#include "engine/content/content_error.h"
#include "tools/pipeline/nesting_guard.h"
#include "tools/pipeline/pipeline.h"

namespace {

using pipeline::kMaxNestingDepth;
using pipeline::NestingSyntax;

std::string Repeat(const std::string& s, size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (size_t i = 0; i < n; ++i) out += s;
  return out;
}

size_t Depth(const std::string& text, NestingSyntax syntax) {
  return pipeline::MeasureNestingDepth(reinterpret_cast<const uint8_t*>(text.data()), text.size(),
                                       syntax);
}

// The same text fed one byte at a time: a state split between chunks must not change the depth.
size_t DepthByteByByte(const std::string& text, NestingSyntax syntax) {
  pipeline::NestingScanner scanner(syntax);
  for (char c : text) scanner.Feed(reinterpret_cast<const uint8_t*>(&c), 1);
  return scanner.Deepest();
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void Write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Expects CompileModel(path) to be refused by the guard, naming the file, depth and limit.
void ExpectRefused(const std::string& path, size_t depth) {
  try {
    pipeline::CompileModel(path);
    ADD_FAILURE() << path << " compiled";
  } catch (const engine::ContentError& e) {
    EXPECT_EQ(e.File(), path);
    EXPECT_NE(e.Problem().find("nests " + std::to_string(depth) + " levels"), std::string::npos)
        << e.what();
    EXPECT_NE(e.Problem().find("limit of " + std::to_string(kMaxNestingDepth)), std::string::npos)
        << e.what();
  }
}

TEST(NestingScanner, BracketsInsideStringsAndCommentsDoNotCount) {
  const struct {
    NestingSyntax syntax;
    std::string text;
    size_t depth;
  } cases[] = {
      {NestingSyntax::kJson, R"({"a": "[[[{{", "b": [1, [2, {"c": "\"]]]["}]]})", 4},
      {NestingSyntax::kJson, "[[]][[[]]]]]][", 3},  // stray closers are the parser's business
      {NestingSyntax::kXml,
       "<?xml version=\"1.0\"?><!DOCTYPE a [<!ELEMENT a ANY>]><!-- <b><c> -->"
       "<a x=\"<b>\" y='/>'><b/><c><![CDATA[<d><e>]]><d><e></e></d></c></a>",
       4},
      {NestingSyntax::kXml, "<a><b/><b /><b x='1'/></a>", 2},
      {NestingSyntax::kXBraces, "xof 0303txt 0032\n// {{{\n# {{\nFrame { \"{\" Mesh { } }\n", 2},
      {NestingSyntax::kXBraces, "a / { b }", 1},  // one slash is not a comment
      {NestingSyntax::kFbxBraces, "; FBX 7.4 {{{\nObjects: { Model: \"{\" { } }\n", 2},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(Depth(c.text, c.syntax), c.depth) << c.text;
    EXPECT_EQ(DepthByteByByte(c.text, c.syntax), c.depth) << c.text;
  }
}

// The glTF half of the issue: 20,000 nested arrays or objects in a node's extras.
TEST(HostileNesting, DeepGltfExtrasAreRefused) {
  const std::string base = ReadAll(std::string(WALKER_SOURCE_DIR) + "/tests/data/three_joint.gltf");
  ASSERT_EQ(base.front(), '{');
  content_test::TempDir dir;
  const std::string arrays = Repeat("[", 20000) + Repeat("]", 20000);
  const std::string objects = Repeat("{\"a\":", 20000) + "0" + Repeat("}", 20000);
  for (const auto& [name, extras] : {std::pair{"arrays.gltf", arrays}, {"objects.gltf", objects}}) {
    const std::string path = dir / name;
    Write(path, "{\"extras\":" + extras + "," + base.substr(1));
    ExpectRefused(path, 20001);
  }
}

TEST(HostileNesting, DeepGlbJsonChunkIsRefused) {
  // A .glb whose JSON chunk is only brackets: the guard reads the chunk, not the header.
  const std::string json = Repeat("[", 30000) + Repeat("]", 30000);
  std::string glb = "glTF";
  auto u32 = [&](uint32_t v) {
    for (int i = 0; i < 4; ++i) glb += char(v >> (8 * i));
  };
  u32(2), u32(uint32_t(20 + json.size())), u32(uint32_t(json.size()));
  glb += "JSON" + json;
  content_test::TempDir dir;
  Write(dir / "deep.glb", glb);
  ExpectRefused(dir / "deep.glb", 30000);
}

TEST(HostileNesting, GltfJustUnderTheLimitCompiles) {
  const std::string base = ReadAll(std::string(WALKER_SOURCE_DIR) + "/tests/data/three_joint.gltf");
  content_test::TempDir dir;
  // The document itself adds one level around the extras.
  const size_t depth = kMaxNestingDepth - 1;
  const std::string path = dir / "deep_ok.gltf";
  Write(path, "{\"extras\":" + Repeat("[", depth) + Repeat("]", depth) + "," + base.substr(1));
  EXPECT_GT(pipeline::CompileModel(path).skeleton.BoneCount(), 0u);
}

// A Collada document with a chain of `depth` nodes; the deepest holds one triangle.
std::string ColladaChain(size_t depth) {
  std::string nodes;
  for (size_t i = 0; i < depth; ++i) nodes += "<node id=\"n" + std::to_string(i) + "\">";
  nodes += "<instance_geometry url=\"#tri\"/>";
  for (size_t i = 0; i < depth; ++i) nodes += "</node>";
  return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<asset><up_axis>Y_UP</up_axis></asset>
<library_geometries><geometry id="tri"><mesh>
<source id="p"><float_array id="pa" count="9">0 0 0 1 0 0 0 1 0</float_array>
<technique_common><accessor source="#pa" count="3" stride="3">
<param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
</accessor></technique_common></source>
<vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
<triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
</mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="scene">)" +
         nodes + R"(</visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
}

// A text .x file with a chain of `depth` frames; the deepest holds one triangle.
std::string XChain(size_t depth) {
  std::string text = "xof 0303txt 0032\n";
  for (size_t i = 0; i < depth; ++i) text += "Frame f" + std::to_string(i) + " {\n";
  text += "Mesh {\n3;\n0.0;0.0;0.0;,\n1.0;0.0;0.0;,\n0.0;1.0;0.0;;\n1;\n3;0,1,2;;\n}\n";
  for (size_t i = 0; i < depth; ++i) text += "}\n";
  return text;
}

TEST(HostileNesting, DeepColladaNodesAreRefused) {
  content_test::TempDir dir;
  Write(dir / "deep.dae", ColladaChain(50000));
  // COLLADA, library_visual_scenes and visual_scene above the nodes, instance_geometry below.
  ExpectRefused(dir / "deep.dae", 50004);
}

TEST(HostileNesting, DeepXFramesAreRefused) {
  content_test::TempDir dir;
  Write(dir / "deep.x", XChain(50000));
  // Mesh adds one level below the frames.
  ExpectRefused(dir / "deep.x", 50001);
}

TEST(HostileNesting, DeepAsciiFbxIsRefused) {
  content_test::TempDir dir;
  Write(dir / "deep.fbx",
        "; FBX 7.4.0 project file\nObjects: " + Repeat("Model: {\n", 40000) + Repeat("}\n", 40000));
  ExpectRefused(dir / "deep.fbx", 40000);
}

// Legal trees far deeper than real skeletons, just under the guard, compile through Assimp and the
// project's own tree walk.
TEST(HostileNesting, ColladaAndXChainsUnderTheLimitCompile) {
  content_test::TempDir dir;
  const size_t chain = kMaxNestingDepth - 8;
  Write(dir / "chain.dae", ColladaChain(chain));
  Write(dir / "chain.x", XChain(chain));
  for (const std::string& path : {dir / "chain.dae", dir / "chain.x"}) {
    engine::ModelData model = pipeline::CompileModel(path);
    EXPECT_GE(model.skeleton.BoneCount(), chain) << path;
    EXPECT_EQ(model.indices.size(), 3u) << path;
  }
}

}  // namespace

namespace {

// Every real file the project reads stays far below the limit; the deepest figures are printed
// (docs/reliability.md quotes them).
TEST(HostileNesting, RealFilesAreFarBelowTheLimit) {
  namespace fs = std::filesystem;
  const std::string roots[] = {WALKER_SHARED_ASSETS, "/usr/share/assimp/models",
                               std::string(WALKER_SOURCE_DIR) + "/tests/data",
                               std::string(WALKER_CONTENT_DIR) + "/src"};
  std::map<std::string, std::pair<size_t, std::string>> deepest;  // per extension
  size_t files = 0;
  for (const std::string& root : roots) {
    std::error_code ec;
    if (!fs::is_directory(root, ec)) continue;
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(root, ec)) {
      if (!entry.is_regular_file(ec)) continue;
      const std::string path = entry.path().string();
      const std::string bytes = ReadAll(path);
      size_t depth = 0;
      if (!pipeline::MeasureSourceNesting(reinterpret_cast<const uint8_t*>(bytes.data()),
                                          bytes.size(), path, &depth))
        continue;
      ++files;
      std::string extension = entry.path().extension().string();
      for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
      auto& worst = deepest[extension];
      if (depth >= worst.first) worst = {depth, path};
      EXPECT_LE(depth, kMaxNestingDepth / 4) << path;
    }
  }
  EXPECT_GT(files, 20u);
  std::printf("%zu files measured\n", files);
  for (const auto& [extension, worst] : deepest) {
    std::printf("deepest %s: %zu levels (%s)\n", extension.c_str(), worst.first,
                worst.second.c_str());
  }
}

}  // namespace
