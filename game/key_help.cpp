#include "game/key_help.h"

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
    {"1", "skeleton overlay"},
    {"2", "skin-weight heatmap"},
    {"3", "bind pose"},
    {"4", "wireframe"},
    {"5", "foot IK: ground rays, targets, knee planes"},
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

}  // namespace

const HelpLine* HelpLines(size_t* count) {
  *count = sizeof(kHelp) / sizeof(kHelp[0]);
  return kHelp;
}

std::string KeyHelpText() {
  std::string text;
  for (const HelpLine& line : kHelp) {
    std::string keys = line.keys;
    keys.resize(keys.size() < 22 ? 22 : keys.size() + 1, ' ');
    text += "  " + keys + " " + line.action + "\n";
  }
  return text;
}

}  // namespace walker
