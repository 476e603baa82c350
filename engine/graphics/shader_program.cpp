#include "engine/graphics/shader_program.h"

#include <stdexcept>

#include "engine/graphics/gl.h"
#include "engine/graphics/shader_library.h"

namespace engine {
namespace {

// The info log of a shader or program object, through the matching pair of GL query functions.
template <typename GetIv, typename GetLog>
std::string InfoLog(GLuint object, GetIv getIv, GetLog getLog) {
  GLint length = 0;
  getIv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(length > 0 ? length : 1, '\0');
  getLog(object, static_cast<GLsizei>(log.size()), nullptr, log.data());
  return log;
}

unsigned CompileStage(GLenum stage, const std::string& file,
                      const std::vector<std::string>& defines) {
  const std::string source = ComposeShader(file, defines);
  const char* text = source.c_str();
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    const std::string log = InfoLog(shader, glGetShaderiv, glGetShaderInfoLog);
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
    const std::string log = InfoLog(program_, glGetProgramiv, glGetProgramInfoLog);
    glDeleteProgram(program_);
    program_ = 0;
    throw std::runtime_error("program " + vertexFile + " + " + fragmentFile + " failed to link:\n" +
                             AnnotateShaderLog(log));
  }
}

ShaderProgram::~ShaderProgram() {
  if (program_) glDeleteProgram(program_);
}

void ShaderProgram::Use() const {
  glUseProgram(program_);
}

int ShaderProgram::Location(const char* uniform) const {
  return glGetUniformLocation(program_, uniform);
}

}  // namespace engine
