#include "game/key_help.h"

#include <algorithm>
#include <vector>

#include "engine/graphics/text_overlay.h"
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

HelpPanel FitHelpPanel(int frameWidth, int frameHeight, float top) {
  // The measures at text scale 1 (stb_easy_font's 7-pixel glyphs); all of them scale with it.
  constexpr float kPad = 12.0f, kGap = 20.0f, kLine = 12.5f, kMinLine = 9.0f, kTitle = 8.0f,
                  kFirstLine = 27.0f;
  constexpr float kMargin = 8.0f;  // from the frame's edges, in pixels
  float keys = 0.0f, actions = engine::TextOverlay::TextWidth(kHelpTitle, 1.0f);
  for (const HelpLine& line : AllLines()) {
    keys = std::max(keys, engine::TextOverlay::TextWidth(line.keys, 1.0f));
    actions = std::max(actions, engine::TextOverlay::TextWidth(line.action, 1.0f));
  }
  const float rows = float(AllLines().size());
  const float width = kPad + keys + kGap + actions + kPad;
  const float room = float(frameHeight) - top - kMargin;
  const float fit = std::min((float(frameWidth) - 2.0f * kMargin) / width,
                             room / (kFirstLine + rows * kLine + kPad));
  HelpPanel panel;
  panel.scale = std::max(1.0f, std::min(2.0f, fit));
  const float s = panel.scale;
  // At the smallest scale the rows close up, down to 9 pixels for 7-pixel glyphs, before the panel
  // runs off the frame.
  const float line = std::max(kMinLine, std::min(kLine, (room / s - kFirstLine - kPad) / rows));
  panel.width = width * s;
  panel.height = (kFirstLine + rows * line + kPad) * s;
  panel.x = std::max(kMargin, float(frameWidth) - panel.width - kMargin);
  panel.y = top;
  panel.pad = kPad * s;
  panel.titleY = panel.y + kTitle * s;
  panel.firstLineY = panel.y + kFirstLine * s;
  panel.line = line * s;
  panel.keyColumn = (keys + kGap) * s;
  return panel;
}

}  // namespace walker
