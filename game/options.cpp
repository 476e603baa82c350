#include "game/options.h"

#include <cmath>
#include <cstdlib>
#include <cstring>

#include "engine/input/keys.h"
#include "game/key_help.h"

namespace walker {
namespace {

bool ParseNumber(const char* text, double* value) {
  char* end = nullptr;
  *value = std::strtod(text, &end);
  return end != text && *end == '\0';
}

bool ParseSize(const std::string& text, int* width, int* height) {
  const size_t x = text.find('x');
  if (x == std::string::npos) return false;
  double w = 0, h = 0;
  if (!ParseNumber(text.substr(0, x).c_str(), &w) || !ParseNumber(text.substr(x + 1).c_str(), &h)) {
    return false;
  }
  if (w < 1 || h < 1 || w > 16384 || h > 16384) return false;
  *width = static_cast<int>(w);
  *height = static_cast<int>(h);
  return true;
}

// "X,Z" or "X,Z,HEADING_DEG", each finite and within 100 km; the heading comes back in radians.
bool ParseSpawn(const std::string& text, Spawn* spawn) {
  double values[3] = {0.0, 0.0, 0.0};
  int count = 0;
  size_t begin = 0;
  for (;;) {
    const size_t comma = text.find(',', begin);
    const size_t end = comma == std::string::npos ? text.size() : comma;
    if (count == 3 || !ParseNumber(text.substr(begin, end - begin).c_str(), &values[count]) ||
        !std::isfinite(values[count]) || std::fabs(values[count]) > 1e5) {
      return false;
    }
    ++count;
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  if (count < 2) return false;
  spawn->x = static_cast<float>(values[0]);
  spawn->z = static_cast<float>(values[1]);
  spawn->heading = static_cast<float>(values[2] * (3.14159265358979 / 180.0));
  return true;
}

}  // namespace

std::string UsageText() {
  std::string text =
      "usage: walker [options]\n"
      "  --headless             render offscreen with the first headless backend that works\n"
      "  --backend glfw|egl|osmesa  pick a backend (egl and osmesa imply --headless)\n"
      "  --size WxH             drawable size (default 1280x720)\n"
      "  --frames N             run N updates, then exit\n"
      "  --dt S                 fixed step in seconds (default 1/60)\n"
      "  --variable-step        one update per frame with the measured frame time\n"
      "  --no-vsync             do not wait for the display's refresh\n"
      "  --msaa N               window samples per pixel: 0 (off), 2, 4 or 8; default 4 on a GPU\n"
      "                         and 0 on a software renderer\n"
      "  --screenshot FILE.png  write the last frame as PNG\n"
      "  --model FILE           a .glb/.gltf or compiled .model to play (default: the hero);\n"
      "                         a source is compiled once into the model cache\n"
      "                         ($WALKER_CACHE_DIR, else ~/.cache/walker)\n"
      "  --no-cache             compile a --model source in memory, without the cache\n"
      "  --clip NAME            the clip to play or pose\n"
      "  --time T               freeze the clip at T seconds; the camera frames the model\n"
      "  --input SCRIPT|FILE    hold keys over game-time ranges, e.g. W:0-2.0,Shift:1.0-2.0, or\n"
      "                         replay a file (as --record writes it)\n"
      "  --stats FILE.json      write position, heading, clips and timings at exit\n"
      "  --idle-clip NAME       the idle clip (default: found by name, e.g. Idle, Robot_Idle)\n"
      "  --walk-clip NAME       the walk clip (default: found by name, e.g. Walk, "
      "Robot_Walking)\n"
      "  --run-clip NAME        the run clip (default: found by name, e.g. Run, RunTrack)\n"
      "  --crowd N              N independently animated characters\n"
      "  --no-cull              draw every prop and crowd member, in view or not (for comparison)\n"
      "  --no-lod               draw every crowd member with its full mesh, however far\n";
  text += "  --view VIEW            start in a debug view: " + DebugViewFlags() + "\n";
  text +=
      "  --bone NAME            the bone the weights view shows\n"
      "  --teach-keys N         thin every clip to N evenly spaced keys at load, so the\n"
      "                         teaching view's snapped twin visibly lags (N >= 2)\n"
      "  --world-json FILE      write the world's colliders and collectibles as JSON, then exit\n"
      "  --spawn X,Z[,DEG]      start the hero at X,Z facing DEG (0 faces +Z, 90 faces +X)\n"
      "  --trace FILE.csv       write the hero's position, heading and grounded state per step\n"
      "  --record FILE          write what the player did (keys, mouse, wheel, gamepad) per\n"
      "                         step; --input FILE replays it\n"
      "  --no-ik                no foot IK: the feet stay as animated, whatever the ground\n"
      "  --ik-legs T,S,F;T,S,F  the legs' thigh, shin and foot bones, for models whose legs are\n"
      "                         not found by name or shape\n"
      "  --help                 this text\n";
  text += "\n--input key names (case-insensitive):";
  for (int k = 0; k < engine::kKeyCount; ++k) {
    text += ' ';
    text += engine::KeyName(static_cast<engine::Key>(k));
  }
  text += "\n\nkeys (the same list as F1 in the game):\n" + KeyHelpText();
  return text;
}

// Long by design: one branch per flag, so each flag's parse, its enum and its error message read
// in one place.
std::optional<Options> ParseOptions(int argc, char** argv, std::string* error) {
  Options options;
  options.game.device.title = "walker";
  bool backendNamed = false;
  for (int i = 1; i < argc; ++i) {
    options.commandLine += (i > 1 ? " " : "") + std::string(argv[i]);
  }
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    auto value = [&](const char** out) {
      if (i + 1 >= argc) {
        *error = flag + " needs a value";
        return false;
      }
      *out = argv[++i];
      return true;
    };
    const char* text = nullptr;
    double number = 0;
    if (flag == "--help" || flag == "-h") {
      options.showHelp = true;
    } else if (flag == "--headless") {
      options.game.device.headless = true;
    } else if (flag == "--backend") {
      if (!value(&text)) return std::nullopt;
      if (!engine::ParseBackend(text, &options.game.device.backend)) {
        *error = std::string("unknown backend '") + text + "' (expected glfw, egl or osmesa)";
        return std::nullopt;
      }
      backendNamed = true;
    } else if (flag == "--size") {
      if (!value(&text)) return std::nullopt;
      if (!ParseSize(text, &options.game.device.width, &options.game.device.height)) {
        *error = std::string("bad --size '") + text + "' (expected WxH, e.g. 1280x720)";
        return std::nullopt;
      }
    } else if (flag == "--frames") {
      if (!value(&text)) return std::nullopt;
      if (!ParseNumber(text, &number) || number < 1 || number != static_cast<long long>(number)) {
        *error = std::string("bad --frames '") + text + "' (expected a whole number >= 1)";
        return std::nullopt;
      }
      options.game.maxUpdates = static_cast<long long>(number);
    } else if (flag == "--dt") {
      if (!value(&text)) return std::nullopt;
      if (!ParseNumber(text, &number) || !(number > 0.0) || number > 1.0) {
        *error = std::string("bad --dt '") + text + "' (expected seconds in (0, 1])";
        return std::nullopt;
      }
      options.game.timing.targetElapsed = number;
    } else if (flag == "--variable-step") {
      options.game.timing.fixedTimeStep = false;
    } else if (flag == "--no-vsync") {
      options.game.device.vsync = false;
    } else if (flag == "--msaa") {
      if (!value(&text)) return std::nullopt;
      if (!ParseNumber(text, &number) ||
          (number != 0 && number != 2 && number != 4 && number != 8)) {
        *error = std::string("bad --msaa '") + text + "' (expected 0, 2, 4 or 8)";
        return std::nullopt;
      }
      options.game.device.msaaSamples = static_cast<int>(number);
    } else if (flag == "--screenshot") {
      if (!value(&text)) return std::nullopt;
      options.game.screenshotPath = text;
    } else if (flag == "--model") {
      if (!value(&text)) return std::nullopt;
      options.modelPath = text;
    } else if (flag == "--clip") {
      if (!value(&text)) return std::nullopt;
      options.clipName = text;
    } else if (flag == "--time") {
      if (!value(&text)) return std::nullopt;
      if (!ParseNumber(text, &number) || !(number >= 0.0) || number > 1e6) {
        *error = std::string("bad --time '") + text + "' (expected seconds >= 0)";
        return std::nullopt;
      }
      options.poseTime = number;
    } else if (flag == "--input") {
      if (!value(&text)) return std::nullopt;
      options.inputScript = text;
    } else if (flag == "--stats") {
      if (!value(&text)) return std::nullopt;
      options.statsPath = text;
    } else if (flag == "--idle-clip" || flag == "--walk-clip" || flag == "--run-clip") {
      if (!value(&text)) return std::nullopt;
      std::string& target = flag == "--idle-clip"   ? options.idleClip
                            : flag == "--walk-clip" ? options.walkClip
                                                    : options.runClip;
      target = text;
    } else if (flag == "--view") {
      if (!value(&text)) return std::nullopt;
      if (!DebugViewFromFlag(text, &options.debugView)) {
        *error = "unknown --view '" + std::string(text) + "' (expected " + DebugViewFlags() + ")";
        return std::nullopt;
      }
    } else if (flag == "--bone") {
      if (!value(&text)) return std::nullopt;
      options.debugBone = text;
    } else if (flag == "--teach-keys") {
      if (!value(&text)) return std::nullopt;
      if (!ParseNumber(text, &number) || number < 2 || number > 10000 ||
          number != static_cast<long long>(number)) {
        *error =
            std::string("bad --teach-keys '") + text + "' (expected a whole number, 2 to 10000)";
        return std::nullopt;
      }
      options.teachKeys = static_cast<int>(number);
    } else if (flag == "--no-ik") {
      options.footIk = false;
    } else if (flag == "--ik-legs") {
      if (!value(&text)) return std::nullopt;
      options.ikLegs = text;
      if (options.ikLegs.find(';') == std::string::npos) {
        *error = "bad --ik-legs '" + options.ikLegs +
                 "' (expected THIGH,SHIN,FOOT;THIGH,SHIN,FOOT, bone names)";
        return std::nullopt;
      }
    } else if (flag == "--no-cull") {
      options.culling = false;
    } else if (flag == "--no-lod") {
      options.levelsOfDetail = false;
    } else if (flag == "--crowd") {
      if (!value(&text)) return std::nullopt;
      if (!ParseNumber(text, &number) || number < 1 || number > 100000) {
        *error = std::string("bad --crowd '") + text + "' (expected 1 to 100000)";
        return std::nullopt;
      }
      options.crowd = static_cast<int>(number);
    } else if (flag == "--world-json") {
      if (!value(&text)) return std::nullopt;
      options.worldJsonPath = text;
    } else if (flag == "--trace") {
      if (!value(&text)) return std::nullopt;
      options.tracePath = text;
    } else if (flag == "--no-cache") {
      options.modelCache = false;
    } else if (flag == "--record") {
      if (!value(&text)) return std::nullopt;
      options.recordPath = text;
    } else if (flag == "--spawn") {
      if (!value(&text)) return std::nullopt;
      Spawn spawn;
      if (!ParseSpawn(text, &spawn)) {
        *error = std::string("bad --spawn '") + text +
                 "' (expected X,Z or X,Z,HEADING_DEG in metres and degrees, e.g. 2,-3,90)";
        return std::nullopt;
      }
      options.spawn = spawn;
    } else {
      *error = "unknown option '" + flag + "'";
      return std::nullopt;
    }
  }
  auto& device = options.game.device;
  if (backendNamed && device.backend != engine::Backend::kGlfw) device.headless = true;
  if (backendNamed && device.backend == engine::Backend::kGlfw && device.headless) {
    *error = "--backend glfw opens a window and cannot be combined with --headless";
    return std::nullopt;
  }
  // Headless runs are reproducible: exactly one fixed step per frame, whatever the wall clock.
  if (device.headless) options.game.lockstep = true;
  return options;
}

}  // namespace walker
