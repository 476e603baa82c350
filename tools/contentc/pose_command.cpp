// contentc pose FILE --clip NAME --time T [--time T ...]: the runtime's pose of one clip at the
// given times, as JSON on stdout (see tools/inspect/pose_report.h for the layout). FILE is a
// .gltf/.glb (compiled in memory through the pipeline, keeping the source's vertex order) or a
// compiled .model (its vertices in the pipeline's fetch order).
// With --explain-vertex V it prints instead, as text, the skinning of that one vertex worked
// through: its bind position, and per influencing bone B^-1, A, the palette matrix P = A B^-1, the
// weight and P v, then the blended matrix M and v' = M v (docs/guide.md shows one).
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/animation/cpu_skinning.h"
#include "engine/content/content_error.h"
#include "engine/content/model_reader.h"
#include "tools/contentc/commands.h"
#include "tools/inspect/pose_report.h"
#include "tools/pipeline/pipeline.h"

namespace contentc {
namespace {

bool IsSource(const std::string& path) {
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos) return false;
  std::string extension = path.substr(dot);
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension == ".gltf" || extension == ".glb" || extension == ".x" || extension == ".fbx" ||
         extension == ".dae";
}

bool ParseTime(const std::string& text, float* time) {
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (errno != 0 || end == text.c_str() || *end != '\0' || !std::isfinite(value)) return false;
  *time = static_cast<float>(value);
  return true;
}

std::string ClipList(const engine::AnimatedModelData& skeleton) {
  std::string list;
  for (const engine::AnimationData& clip : skeleton.Animations()) {
    list += (list.empty() ? "" : ", ") + ("'" + clip.name + "'");
  }
  return list.empty() ? "none" : list;
}

// Three 4x4 matrices side by side, row by row, under their titles.
void PrintMatrices(const char* const titles[3], const glm::mat4* const matrices[3]) {
  std::printf("   %-33s%-33s%s\n", titles[0], titles[1], titles[2]);
  for (int row = 0; row < 4; ++row) {
    for (int m = 0; m < 3; ++m) {
      const glm::mat4& a = *matrices[m];
      std::printf("   [%6.3f %6.3f %6.3f %6.3f]", a[0][row], a[1][row], a[2][row], a[3][row]);
    }
    std::printf("\n");
  }
}

void PrintVector(const char* name, const glm::vec3& v) {
  std::printf("%s = (%.3f, %.3f, %.3f)\n", name, v.x, v.y, v.z);
}

// The worked skinning of one vertex at the first time; the final position is the pose report's.
void ExplainVertex(const engine::ModelData& model, int clip, size_t vertexIndex,
                   const inspect::PoseFrame& frame) {
  const engine::AnimatedModelData& skeleton = model.skeleton;
  const engine::SkinnedVertex& vertex = model.vertices[vertexIndex];
  std::vector<glm::mat4> palette(skeleton.BoneCount());
  for (size_t b = 0; b < palette.size(); ++b) {
    palette[b] = frame.absolute[b] * skeleton.BonesInverseBindPose()[b];
  }
  std::printf("vertex %zu, clip '%s' at t = %g s\n", vertexIndex,
              skeleton.Animations()[clip].name.c_str(), frame.time);
  PrintVector("v (bind pose, model space)", vertex.position);
  // The shader's weights: the fourth is whatever the first three leave.
  const float w[4] = {vertex.weights.x, vertex.weights.y, vertex.weights.z,
                      1.0f - (vertex.weights.x + vertex.weights.y + vertex.weights.z)};
  const glm::vec4 v(vertex.position, 1.0f);
  for (int k = 0; k < 4; ++k) {
    if (w[k] == 0.0f || vertex.joints[k] >= palette.size()) continue;
    const size_t bone = vertex.joints[k];
    std::printf("\nbone %zu '%s', weight w = %.3f\n", bone, skeleton.BoneNames()[bone].c_str(),
                w[k]);
    const glm::mat4 inverseBind = skeleton.BonesInverseBindPose()[bone];
    const char* titles[3] = {"B^-1 (inverse bind)", "A (absolute, now)", "P = A B^-1 (palette)"};
    const glm::mat4* matrices[3] = {&inverseBind, &frame.absolute[bone], &palette[bone]};
    PrintMatrices(titles, matrices);
    PrintVector("P v", glm::vec3(palette[bone] * v));
  }
  const glm::mat4 blended = engine::SkinMatrix(vertex, palette.data(), palette.size());
  std::printf("\nM = sum of w P:\n");
  for (int row = 0; row < 4; ++row) {
    std::printf("   [%6.3f %6.3f %6.3f %6.3f]\n", blended[0][row], blended[1][row], blended[2][row],
                blended[3][row]);
  }
  PrintVector("v' = M v", frame.positions[vertexIndex]);
}

}  // namespace

int RunPose(const Args& args) {
  const Command* self = nullptr;
  for (const Command& command : Commands())
    if (std::string(command.name) == "pose") self = &command;
  std::string file, clipName;
  bool clipGiven = false;
  std::vector<float> times;
  long long explain = -1;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--clip" && i + 1 < args.size()) {
      clipName = args[++i];
      clipGiven = true;
    } else if (args[i] == "--time" && i + 1 < args.size()) {
      float time = 0.0f;
      if (!ParseTime(args[++i], &time)) return Error("--time: '" + args[i] + "' is not a number");
      times.push_back(time);
    } else if (args[i] == "--explain-vertex" && i + 1 < args.size()) {
      char* end = nullptr;
      explain = std::strtoll(args[++i].c_str(), &end, 10);
      if (end == args[i].c_str() || *end != '\0' || explain < 0) {
        return Error("--explain-vertex: '" + args[i] + "' is not a vertex index");
      }
    } else if (file.empty() && !args[i].empty() && args[i][0] != '-') {
      file = args[i];
    } else {
      return UsageError(*self);
    }
  }
  if (file.empty() || times.empty()) return UsageError(*self);

  // A source keeps its vertex order, so the report's vertices (and --explain-vertex V) are the
  // source file's.
  pipeline::CompileOptions sourceOrder;
  sourceOrder.vertexOrder = pipeline::VertexOrder::kSource;
  try {
    const engine::ModelData model = IsSource(file)
                                        ? pipeline::CompileModel(file, nullptr, sourceOrder)
                                        : engine::ReadModelFile(file);
    const engine::AnimatedModelData& skeleton = model.skeleton;
    int clip = -1;
    for (size_t c = 0; c < skeleton.Animations().size() && clip < 0; ++c) {
      if (skeleton.Animations()[c].name == clipName) clip = static_cast<int>(c);
    }
    // Without --clip a file with a single clip (often unnamed) poses that one.
    if (!clipGiven && skeleton.Animations().size() == 1) clip = 0;
    if (clip < 0) {
      return Error(file + ": " +
                   (clipGiven ? "no clip '" + clipName + "'" : std::string("--clip is required")) +
                   " (clips: " + ClipList(skeleton) + ")");
    }
    const std::vector<inspect::PoseFrame> frames = inspect::ComputePoseReport(model, clip, times);
    if (explain >= 0) {
      if (static_cast<unsigned long long>(explain) >= model.vertices.size()) {
        return Error(file + ": --explain-vertex " + std::to_string(explain) + " is out of range (" +
                     std::to_string(model.vertices.size()) + " vertices)");
      }
      ExplainVertex(model, clip, static_cast<size_t>(explain), frames[0]);
    } else {
      inspect::WritePoseReportJson(stdout, model, clip, frames);
    }
    return std::fflush(stdout) == 0 ? 0 : Error("cannot write to stdout");
  } catch (const engine::ContentError& e) {
    return Error(e.what());
  } catch (const std::exception& e) {
    return Error(file + ": " + e.what());
  }
}

}  // namespace contentc
