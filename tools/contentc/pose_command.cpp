// contentc pose FILE --clip NAME --time T [--time T ...]: the runtime's pose of one clip at the
// given times, as JSON on stdout (see engine/animation/pose_report.h for the layout). FILE is a
// .gltf/.glb (compiled in memory through the pipeline) or a compiled .model.
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "engine/animation/pose_report.h"
#include "engine/content/content_error.h"
#include "engine/content/model_reader.h"
#include "tools/contentc/commands.h"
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
  for (const engine::AnimationData& clip : skeleton.animations) {
    list += (list.empty() ? "" : ", ") + ("'" + clip.name + "'");
  }
  return list.empty() ? "none" : list;
}

}  // namespace

int RunPose(const Args& args) {
  const Command* self = nullptr;
  for (const Command& command : Commands())
    if (std::string(command.name) == "pose") self = &command;
  std::string file, clipName;
  bool clipGiven = false;
  std::vector<float> times;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--clip" && i + 1 < args.size()) {
      clipName = args[++i];
      clipGiven = true;
    } else if (args[i] == "--time" && i + 1 < args.size()) {
      float time = 0.0f;
      if (!ParseTime(args[++i], &time)) return Error("--time: '" + args[i] + "' is not a number");
      times.push_back(time);
    } else if (file.empty() && !args[i].empty() && args[i][0] != '-') {
      file = args[i];
    } else {
      return UsageError(*self);
    }
  }
  if (file.empty() || times.empty()) return UsageError(*self);

  try {
    const engine::ModelData model =
        IsSource(file) ? pipeline::CompileModel(file) : engine::ReadModelFile(file);
    const engine::AnimatedModelData& skeleton = model.skeleton;
    int clip = -1;
    for (size_t c = 0; c < skeleton.animations.size() && clip < 0; ++c) {
      if (skeleton.animations[c].name == clipName) clip = static_cast<int>(c);
    }
    // Without --clip a file with a single clip (often unnamed) poses that one.
    if (!clipGiven && skeleton.animations.size() == 1) clip = 0;
    if (clip < 0) {
      return Error(file + ": " +
                   (clipGiven ? "no clip '" + clipName + "'" : std::string("--clip is required")) +
                   " (clips: " + ClipList(skeleton) + ")");
    }
    const std::vector<engine::PoseFrame> frames = engine::ComputePoseReport(model, clip, times);
    engine::WritePoseReportJson(stdout, model, clip, frames);
    return std::fflush(stdout) == 0 ? 0 : Error("cannot write to stdout");
  } catch (const engine::ContentError& e) {
    return Error(e.what());
  } catch (const std::exception& e) {
    return Error(file + ": " + e.what());
  }
}

}  // namespace contentc
