#include "game/key_help.h"

#include <vector>

#include "game/debug_view.h"

namespace walker {
namespace {

constexpr HelpLine kHelp[] = {
    {"WASD / arrows", "move, relative to the camera"},
    {"Shift", "run"},
    {"Space", "jump (standing or on the move)"},
    {"G", "wave"},
    {"R", "restart the round: gems back, hero at start"},
    {"Mouse drag", "orbit the camera"},
    {"Mouse wheel", "zoom"},
    {"Q / E", "orbit (view 2: pick the heatmap bone)"},
    {"Gamepad", "left stick move, right stick orbit"},
    {"", "LB run, A jump"},
    {"1", nullptr},  // the debug views' lines come from debug_view.h's table
    {"C", "clip browser: play each clip in turn"},
    {"- / =", "clip browser: slower / faster"},
    {"T", "teaching view: keys, snapped twin"},
    {"M", "teaching view: slow motion x1/2/4/10"},
    {"N", "teaching view: pause, one step a press"},
    {"P", "pause / resume"},
    {"F12", "screenshot"},
    {"F1", "this help"},
    {"Esc", "quit"},
};

// kHelp with the debug views' lines in place of its placeholder, built once.
const std::vector<HelpLine>& AllLines() {
  static const std::vector<HelpLine> lines = [] {
    std::vector<HelpLine> all;
    for (const HelpLine& line : kHelp) {
      if (line.action) {
        all.push_back(line);
        continue;
      }
      for (int i = 1; i < kDebugViewCount; ++i)
        all.push_back({kDebugViews[i].key, kDebugViews[i].help});
    }
    return all;
  }();
  return lines;
}

}  // namespace

const HelpLine* HelpLines(size_t* count) {
  *count = AllLines().size();
  return AllLines().data();
}

std::string KeyHelpText() {
  std::string text;
  for (const HelpLine& line : AllLines()) {
    std::string keys = line.keys;
    keys.resize(keys.size() < 22 ? 22 : keys.size() + 1, ' ');
    text += "  " + keys + " " + line.action + "\n";
  }
  return text;
}

}  // namespace walker
