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

}  // namespace walker
