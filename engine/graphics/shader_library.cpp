#include "engine/graphics/shader_library.h"

#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "engine/content/palette_limit.h"
#include "engine/graphics/heatmap_palette.h"

namespace engine {
namespace {

// Source-string numbers are indices into EmbeddedShaders() plus one; 0 is the generated preamble.
int SourceNumber(std::string_view name) {
  const auto& shaders = EmbeddedShaders();
  for (size_t i = 0; i < shaders.size(); ++i) {
    if (name == shaders[i].name) return static_cast<int>(i) + 1;
  }
  return 0;
}

void Expand(std::string_view file, std::set<std::string>& included, std::ostringstream& out) {
  const char* text = FindShaderSource(file);
  if (!text) throw std::runtime_error("shader '" + std::string(file) + "' is not in shaders/");
  const int number = SourceNumber(file);
  out << "#line 1 " << number << "\n";
  std::istringstream lines(text);
  std::string line;
  int lineNumber = 0;
  static const std::regex includeLine(R"(^\s*#\s*include\s+"([^"]+)\"\s*$)");
  while (std::getline(lines, line)) {
    ++lineNumber;
    std::smatch match;
    if (std::regex_match(line, match, includeLine)) {
      const std::string name = match[1];
      if (included.insert(name).second) {
        if (!FindShaderSource(name)) {
          throw std::runtime_error(std::string(file) + ":" + std::to_string(lineNumber) +
                                   ": included shader '" + name + "' is not in shaders/");
        }
        Expand(name, included, out);
      }
      out << "#line " << (lineNumber + 1) << " " << number << "\n";
      continue;
    }
    if (line.rfind("#version", 0) == 0) {
      out << "\n";  // the preamble owns the version line; keep the numbering
      continue;
    }
    out << line << "\n";
  }
}

}  // namespace

const char* FindShaderSource(std::string_view name) {
  for (const auto& shader : EmbeddedShaders()) {
    if (name == shader.name) return shader.source;
  }
  return nullptr;
}

std::string ShaderSourceName(int sourceNumber) {
  const auto& shaders = EmbeddedShaders();
  if (sourceNumber >= 1 && sourceNumber <= static_cast<int>(shaders.size())) {
    return shaders[sourceNumber - 1].name;
  }
  return "<preamble>";
}

std::string ComposeShader(std::string_view stageFile, const std::vector<std::string>& defines) {
  std::ostringstream out;
  out << "#version 330 core\n";
  out << "#define MAX_BONES " << kMaxPaletteBones << "\n";
  out << "#define HEATMAP_STOPS " << kHeatmapStops << "\n";
  for (const auto& define : defines) out << "#define " << define << "\n";
  std::set<std::string> included;
  included.insert(std::string(stageFile));
  Expand(stageFile, included, out);
  return out.str();
}

std::string AnnotateShaderLog(const std::string& log) {
  // Mesa writes "0:12(5): error", NVIDIA "0(12) : error": both name the source string first.
  static const std::regex mesa(R"((\d+):(\d+)\((\d+)\))");
  static const std::regex nvidia(R"((\d+)\((\d+)\))");
  std::string result;
  std::smatch match;
  std::string rest = log;
  const std::regex& pattern = std::regex_search(log, mesa) ? mesa : nvidia;
  while (std::regex_search(rest, match, pattern)) {
    result += match.prefix();
    const int source = std::stoi(match[1]);
    result += ShaderSourceName(source) + ":" + std::string(match[2]);
    rest = match.suffix();
  }
  return result + rest;
}

}  // namespace engine
