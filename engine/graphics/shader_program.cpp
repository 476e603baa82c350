#include "engine/graphics/shader_program.h"

#include <stdexcept>

#include "engine/graphics/gl.h"
#include "engine/graphics/shader_library.h"

namespace engine {
namespace {

unsigned CompileStage(GLenum stage, const std::string& file, const std::vector<std::string>& defines) {
  const std::string source = ComposeShader(file, defines);
  const char* text = source.c_str();
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(length > 0 ? length : 1, '\0');
    glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
    glDeleteShader(shader);
    throw std::runtime_error("shader " + file + " failed to compile:\n" + AnnotateShaderLog(log));
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::string& vertexFile, const std::string& fragmentFile,
                             const std::vector<std::string>& defines) {
  const GLuint vertex = CompileStage(GL_VERTEX_SHADER, vertexFile, defines);
  GLuint fragment = 0;
  try {
    fragment = CompileStage(GL_FRAGMENT_SHADER, fragmentFile, defines);
  } catch (...) {
    glDeleteShader(vertex);
    throw;
  }
  program_ = glCreateProgram();
  glAttachShader(program_, vertex);
  glAttachShader(program_, fragment);
  glLinkProgram(program_);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetProgramiv(program_, GL_INFO_LOG_LENGTH, &length);
    std::string log(length > 0 ? length : 1, '\0');
    glGetProgramInfoLog(program_, static_cast<GLsizei>(log.size()), nullptr, log.data());
    glDeleteProgram(program_);
    program_ = 0;
    throw std::runtime_error("program " + vertexFile + " + " + fragmentFile +
                             " failed to link:\n" + AnnotateShaderLog(log));
  }
}

ShaderProgram::~ShaderProgram() {
  if (program_) glDeleteProgram(program_);
}

void ShaderProgram::Use() const { glUseProgram(program_); }

int ShaderProgram::Location(const char* uniform) const {
  return glGetUniformLocation(program_, uniform);
}

}  // namespace engine
