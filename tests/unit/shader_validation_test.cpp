// Every embedded shader stage, composed exactly as the engine composes it (version, MAX_BONES from
// palette_limit.h, includes), passes Khronos' reference compiler glslangValidator.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "engine/graphics/shader_library.h"
#include "support/image_compare.h"

namespace {

std::string RunCapture(const std::string& command, int* exitCode) {
  std::string output;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) {
    *exitCode = -1;
    return output;
  }
  char buffer[512];
  while (fgets(buffer, sizeof(buffer), pipe)) output += buffer;
  const int status = pclose(pipe);
  *exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return output;
}

bool HasValidator() {
  int code = 0;
  RunCapture("command -v glslangValidator", &code);
  return code == 0;
}

// Writes the composed source of `stageFile` (with `defines`) under the test output as `outputName`
// and runs glslangValidator on it; returns its log, empty when it compiled.
std::string ValidateComposed(const std::string& stageFile, const std::vector<std::string>& defines,
                             const std::string& outputName, bool vertex) {
  const std::string path = testing_support::TestOutputPath(outputName);
  std::ofstream(path) << engine::ComposeShader(stageFile, defines);
  int code = 0;
  const std::string output = RunCapture(
      "glslangValidator -S " + std::string(vertex ? "vert" : "frag") + " " + path, &code);
  if (code == 0) return "";
  return output.empty() ? "glslangValidator failed" : engine::AnnotateShaderLog(output);
}

TEST(ShaderValidation, EveryStageCompilesWithGlslang) {
  if (!HasValidator()) GTEST_SKIP() << "glslangValidator not installed (Debian: glslang-tools)";
  int stages = 0;
  for (const auto& shader : engine::EmbeddedShaders()) {
    const std::string name = shader.name;
    const bool vertex = name.size() > 5 && name.substr(name.size() - 5) == ".vert";
    const bool fragment = name.size() > 5 && name.substr(name.size() - 5) == ".frag";
    if (!vertex && !fragment) continue;
    ++stages;
    EXPECT_EQ(ValidateComposed(name, {}, "composed_" + name, vertex), "") << name;
  }
  EXPECT_GE(stages, 4);
}

// The instanced crowd stage is compiled once per skin variant and once as the pass-through
// baseline; each of those sources must compile too, not only the default one.
TEST(ShaderValidation, EveryInstancedSkinVariantCompilesWithGlslang) {
  if (!HasValidator()) GTEST_SKIP() << "glslangValidator not installed (Debian: glslang-tools)";
  for (const char* define :
       {"SKIN_INFLUENCES 1", "SKIN_INFLUENCES 2", "SKIN_INFLUENCES 4", "PASS_THROUGH 1"}) {
    std::string label = define;
    for (char& c : label) c = c == ' ' ? '_' : c;
    EXPECT_EQ(ValidateComposed("animated_model_instanced.vert", {define},
                               "composed_instanced_" + label + ".vert", true),
              "")
        << define;
  }
}

TEST(ShaderValidation, ComposedSourceCarriesTheEnginePaletteLimit) {
  const std::string source = engine::ComposeShader("animated_model.vert");
  EXPECT_EQ(source.rfind("#version 330 core\n", 0), 0u);
  EXPECT_NE(source.find("#define MAX_BONES "), std::string::npos);
  EXPECT_EQ(source.find("#include"), std::string::npos);
}

TEST(ShaderValidation, MissingShaderIsNamed) {
  try {
    engine::ComposeShader("no_such_shader.vert");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("no_such_shader.vert"), std::string::npos);
  }
}

}  // namespace
