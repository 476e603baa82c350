#pragma once
// ShaderProgram: a linked GLSL program made from embedded shaders/ files.
//
// Sources go through ComposeShader(), so every stage gets the engine's #defines and its includes.
// Compile and link errors throw std::runtime_error with the log rewritten to name the shader file
// and line. Uniform locations are looked up by the effects once, after linking, never per draw.

#include <string>
#include <vector>

namespace engine {

class ShaderProgram {
 public:
  ShaderProgram(const std::string& vertexFile, const std::string& fragmentFile,
                const std::vector<std::string>& defines = {});
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  unsigned Handle() const { return program_; }
  void Use() const;
  int Location(const char* uniform) const;  // -1 when the uniform is unused

 private:
  unsigned program_ = 0;
};

}  // namespace engine
