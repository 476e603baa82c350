// contentc contact-sheet FILE [--clip NAME] [--frames N | --time T ...] [--bind] -o OUT.png:
// poses of a model rendered headless into one labelled PNG (tools/inspect/contact_sheet.h).
// FILE is a .gltf/.glb (compiled in memory) or a compiled .model. --skeleton draws the bones on
// top, --heatmap BONE shades the mesh by that bone's weight, --view picks the camera direction,
// --zoom F makes a close-up F times nearer, looking at --focus-height H (0: the model's feet, 1:
// its top), --lod shows each pose at every level of detail, textured and then as bone regions with
// their triangles' edges.
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "engine/content/content_error.h"
#include "engine/content/model_reader.h"
#include "engine/graphics/graphics_device.h"
#include "engine/graphics/mesh_lod.h"
#include "tools/contentc/commands.h"
#include "tools/inspect/contact_sheet.h"
#include "tools/pipeline/pipeline.h"

namespace contentc {
namespace {

bool EndsWithSourceExtension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos) return false;
  std::string extension = path.substr(dot);
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension == ".gltf" || extension == ".glb";
}

bool ParseNumber(const std::string& text, double* value) {
  errno = 0;
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return errno == 0 && end != text.c_str() && *end == '\0' && std::isfinite(*value);
}

bool ParseCount(const std::string& text, int low, int high, int* count) {
  double value = 0.0;
  if (!ParseNumber(text, &value) || value != std::floor(value) || value < low || value > high)
    return false;
  *count = static_cast<int>(value);
  return true;
}

bool ParseSize(const std::string& text, int* width, int* height) {
  const auto x = text.find('x');
  if (x == std::string::npos) return false;
  return ParseCount(text.substr(0, x), 16, 4096, width) &&
         ParseCount(text.substr(x + 1), 16, 4096, height);
}

// Directions the camera looks along (towards the model), for a model facing +Z with Y up.
bool ParseView(const std::string& name, glm::vec3* direction) {
  if (name == "three-quarter") {
    *direction = inspect::PosePictureOptions().viewDirection;
  } else if (name == "side") {
    *direction = glm::vec3(-1.0f, -0.12f, 0.0f);  // from the character's left
  } else if (name == "front") {
    *direction = glm::vec3(0.0f, -0.12f, -1.0f);
  } else {
    return false;
  }
  return true;
}

const engine::AnimationData* FindClip(const engine::AnimatedModelData& skeleton,
                                      const std::string& name) {
  for (const engine::AnimationData& clip : skeleton.Animations())
    if (clip.name == name) return &clip;
  return nullptr;
}

std::string ClipNames(const engine::AnimatedModelData& skeleton) {
  std::string list;
  for (const engine::AnimationData& clip : skeleton.Animations())
    list += (list.empty() ? "'" : ", '") + clip.name + "'";
  return list.empty() ? "none" : list;
}

}  // namespace

int RunContactSheet(const Args& args) {
  const Command* self = nullptr;
  for (const Command& command : Commands())
    if (std::string(command.name) == "contact-sheet") self = &command;
  std::string file, output, clipName, heatmapBone;
  bool clipGiven = false, bind = false, lod = false;
  int frameCount = 8;
  std::vector<float> times;
  inspect::ContactSheetRequest request;
  engine::DeviceSettings settings;
  settings.headless = true;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    const bool hasValue = i + 1 < args.size();
    double number = 0.0;
    if (arg == "--clip" && hasValue) {
      clipName = args[++i];
      clipGiven = true;
    } else if (arg == "--frames" && hasValue) {
      if (!ParseCount(args[++i], 1, 256, &frameCount))
        return Error("--frames: '" + args[i] + "' is not a count from 1 to 256");
    } else if (arg == "--time" && hasValue) {
      if (!ParseNumber(args[++i], &number))
        return Error("--time: '" + args[i] + "' is not a number");
      times.push_back(static_cast<float>(number));
    } else if (arg == "--columns" && hasValue) {
      if (!ParseCount(args[++i], 1, 256, &request.columns))
        return Error("--columns: '" + args[i] + "' is not a count from 1 to 256");
    } else if (arg == "--size" && hasValue) {
      if (!ParseSize(args[++i], &request.cellWidth, &request.cellHeight))
        return Error("--size: '" + args[i] + "' is not WxH with sides from 16 to 4096");
    } else if (arg == "--backend" && hasValue) {
      if (!engine::ParseBackend(args[++i], &settings.backend) ||
          settings.backend == engine::Backend::kGlfw)
        return Error("--backend: '" + args[i] + "' is not egl or osmesa");
    } else if (arg == "--view" && hasValue) {
      if (!ParseView(args[++i], &request.picture.viewDirection))
        return Error("--view: '" + args[i] + "' is not three-quarter, side or front");
    } else if (arg == "--zoom" && hasValue) {
      if (!ParseNumber(args[++i], &number) || number < 1.0 || number > 64.0)
        return Error("--zoom: '" + args[i] + "' is not a number from 1 to 64");
      request.picture.zoom = static_cast<float>(number);
    } else if (arg == "--focus-height" && hasValue) {
      if (!ParseNumber(args[++i], &number) || number < 0.0 || number > 1.0)
        return Error("--focus-height: '" + args[i] + "' is not a number from 0 to 1");
      request.picture.focus.y = static_cast<float>(number);
    } else if (arg == "--heatmap" && hasValue) {
      heatmapBone = args[++i];
    } else if (arg == "-o" && hasValue) {
      output = args[++i];
    } else if (arg == "--bind") {
      bind = true;
    } else if (arg == "--lod") {
      lod = true;
    } else if (arg == "--skeleton") {
      request.picture.skeleton = true;
    } else if (arg == "--no-labels") {
      request.labels = false;
    } else if (file.empty() && !arg.empty() && arg[0] != '-') {
      file = arg;
    } else {
      return UsageError(*self);
    }
  }
  if (file.empty() || output.empty()) return UsageError(*self);

  try {
    auto model = std::make_shared<engine::ModelData>(
        EndsWithSourceExtension(file) ? pipeline::CompileModel(file) : engine::ReadModelFile(file));
    const engine::AnimatedModelData& skeleton = model->skeleton;
    const engine::AnimationData* clip = nullptr;
    if (clipGiven) {
      clip = FindClip(skeleton, clipName);
      if (!clip)
        return Error(file + ": no clip '" + clipName + "' (clips: " + ClipNames(skeleton) + ")");
    }
    if (bind) request.frames.push_back({});
    if (clip) {
      if (times.empty()) {
        for (const inspect::SheetFrame& frame : inspect::EvenFrames(*clip, frameCount))
          request.frames.push_back(frame);
      }
      for (float time : times) request.frames.push_back({clip->name, time});
    } else if (!times.empty()) {
      return Error("--time needs --clip");
    }
    // Without a clip, a sheet of the bind pose alone.
    if (request.frames.empty()) request.frames.push_back({});
    if (lod) {
      // Each pose at every level, textured, then the same as regions with their edges.
      std::vector<inspect::SheetFrame> levels;
      for (const inspect::SheetFrame& frame : request.frames) {
        for (int regions = 0; regions < 2; ++regions) {
          for (int level = 0; level < engine::kLodLevels; ++level) {
            inspect::SheetFrame cell = frame;
            cell.lod = level;
            cell.regions = regions == 1;
            levels.push_back(cell);
          }
        }
      }
      request.frames = levels;
    }
    if (!heatmapBone.empty()) {
      for (size_t b = 0; b < skeleton.BoneCount() && request.picture.heatmapBone < 0; ++b)
        if (skeleton.BoneNames()[b] == heatmapBone)
          request.picture.heatmapBone = static_cast<int>(b);
      if (request.picture.heatmapBone < 0) return Error(file + ": no bone '" + heatmapBone + "'");
    }
    request.model = model;
    settings.width = request.cellWidth;
    settings.height = request.cellHeight;
    std::unique_ptr<engine::GraphicsDevice> device = engine::GraphicsDevice::Create(settings);
    const engine::Image sheet = inspect::RenderContactSheet(*device, request);
    engine::SavePng(sheet, output);
    std::printf("%s: %d frames, %dx%d pixels\n", output.c_str(),
                static_cast<int>(request.frames.size()), sheet.width, sheet.height);
    return 0;
  } catch (const engine::ContentError& e) {
    return Error(e.what());
  } catch (const std::exception& e) {
    return Error(file + ": " + e.what());
  }
}

}  // namespace contentc
