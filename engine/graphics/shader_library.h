#pragma once
// ShaderLibrary: the GLSL sources of shaders/, embedded into the engine at build time.
//
// Each entry is a file name ("static_model.vert") and its text. ComposeShader() builds a complete
// source from a stage file: the #version line, the engine's #defines (for example MAX_BONES from
// palette_limit.h), then each "#include "name"" expanded once. Every chunk is preceded by a
// "#line 1 N" directive, and ShaderSourceName(N) maps the number back to the file, so a compile
// error can name the file and line it came from.

#include <string>
#include <string_view>
#include <vector>

namespace engine {

struct EmbeddedShader {
  const char* name;
  const char* source;
};

// Defined in the generated embedded_shaders.cpp.
const std::vector<EmbeddedShader>& EmbeddedShaders();

// Returns the text of an embedded shader file, or nullptr when there is none of that name.
const char* FindShaderSource(std::string_view name);

// The file name behind a "#line 1 N" source-string number used by ComposeShader().
std::string ShaderSourceName(int sourceNumber);

// A complete GLSL 330 core source for `stageFile`, with `defines` ("NAME VALUE" each) inserted.
// Throws std::runtime_error naming the file when it or an included file is missing.
std::string ComposeShader(std::string_view stageFile, const std::vector<std::string>& defines = {});

// Rewrites a GL info log so "0(12)" style locations read "file.glsl:12".
std::string AnnotateShaderLog(const std::string& log);

}  // namespace engine
