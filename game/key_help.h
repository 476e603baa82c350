#pragma once
// KeyHelp: the demo's controls, one line per key or group of keys. The F1 overlay draws these
// lines and `walker --help` prints them, so the two cannot drift apart; a test checks that every
// key the game's code reads is named here.
//
// Layout: a static array of {keys, action} pairs of string literals. The keys column names keys
// by their script names (engine/input/keys.h), separated by " / ", with two group words: "WASD"
// (W, A, S, D) and "arrows" (Up, Down, Left, Right).

#include <cstddef>
#include <string>

namespace walker {

struct HelpLine {
  const char* keys;
  const char* action;
};

// The lines in the order the overlay shows them; `count` receives their number.
const HelpLine* HelpLines(size_t* count);

// The same lines as plain text, one per line, indented, for the terminal.
std::string KeyHelpText();

// Where the F1 overlay draws the lines in a frame of the given size: top right, from `top` down
// (the bottom of what the overlay shows above it, plus a margin), at the largest text scale (up to
// the overlay's 2) at which the widest key, the widest action and every row fit; never below scale
// 1, where the glyphs stop being readable. Pixels, origin top left; actions start keyColumn to the
// right of the keys.
struct HelpPanel {
  float x = 0.0f, y = 0.0f, width = 0.0f, height = 0.0f;
  float scale = 2.0f, pad = 0.0f, titleY = 0.0f, firstLineY = 0.0f, line = 0.0f, keyColumn = 0.0f;
};
constexpr const char* kHelpTitle = "walker - controls";
HelpPanel FitHelpPanel(int frameWidth, int frameHeight, float top);

}  // namespace walker
