#pragma once
// InputScript: what a player does over game time, for headless play, tests and replaying a
// --record file.
//
// Text form: entries separated by commas or new lines; '#' starts a comment to the end of the line;
// times are seconds of game time.
//   KEY:START-END        the key (or MouseLeft, MouseRight, MouseMiddle) is down in the steps whose
//                        start time t has START <= t < END, e.g. "W:0-2.0,Shift:1.0-2.0". A range
//                        that begins and ends inside one step holds no step start, so it is queued
//                        as one press instead, as a real key tapped between two polls is (and a
//                        held key is re-pressed).
//   Mouse:T:DX:DY        the step holding T gets a mouse motion of (DX, DY) window pixels.
//   Wheel:T:STEPS        the step holding T gets STEPS wheel steps.
//   Pad:T:LX:LY:RX:RY:RUN:ACTION
//                        the gamepad's sticks and its two buttons (0 or 1) from the step holding T
//                        on, until the next Pad entry.
//   End:T                nothing happens; the script lasts at least to the step holding T (a
//                        record ends with one, so a replay runs as many steps as the played run).
// Apply() writes everything through the same InputState setters the window uses, so scripted and
// real play take one path. Layout: flat vectors, parsed once, the timed ones sorted by time so a
// step finds its entries by binary search; Apply() never allocates.

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/input/input_state.h"

namespace engine {

struct KeyRange {
  Key key = Key::kW;
  int mouseButton = -1;  // 0 left, 1 right, 2 middle: the range is that button's, not key's
  double start = 0.0;
  double end = 0.0;
};

struct MouseMotion {
  double time = 0.0;
  glm::vec2 delta{0.0f};
};

struct WheelTurn {
  double time = 0.0;
  float steps = 0.0f;
};

struct GamepadChange {
  double time = 0.0;
  GamepadState state;
};

class InputScript {
 public:
  // Throws std::invalid_argument that starts with `source` (e.g. "--input" or a file name) and
  // names the bad entry, its line, and what is wrong with it.
  static InputScript Parse(const std::string& text, const std::string& source = "--input");
  // The --input argument: a file holding a script (what --record writes) when one of that name
  // exists, else the script itself. Throws as Parse() does; a file that cannot be read is named.
  static InputScript FromArgument(const std::string& argument);

  // For the step [stepStart, stepEnd): sets each scripted key and button to whether any of its
  // ranges holds stepStart, queues a press for each range that lies inside the step without
  // holding its start, and adds the step's mouse motion, wheel and gamepad state. Keys, buttons
  // and devices the script never names are left alone, so a real keyboard can still drive them.
  void Apply(double stepStart, double stepEnd, InputState& input) const;
  // The state at one instant, with no taps: Apply(time, time, input).
  void Apply(double time, InputState& input) const { Apply(time, time, input); }

  const std::vector<KeyRange>& Ranges() const { return ranges_; }
  const std::vector<MouseMotion>& MouseMotions() const { return motions_; }
  const std::vector<WheelTurn>& WheelTurns() const { return wheels_; }
  const std::vector<GamepadChange>& GamepadChanges() const { return pads_; }
  bool Empty() const {
    return ranges_.empty() && motions_.empty() && wheels_.empty() && pads_.empty();
  }
  // The latest time any entry names: a headless run with no --frames runs through the step
  // holding it.
  double EndTime() const;

 private:
  std::vector<KeyRange> ranges_;
  std::vector<MouseMotion> motions_;
  std::vector<WheelTurn> wheels_;
  std::vector<GamepadChange> pads_;
  double end_ = 0.0;  // the latest End entry
  // The distinct keys and buttons named, in first-seen order: the only ones Apply() writes.
  std::vector<Key> keys_;
  std::vector<int> buttons_;
};

}  // namespace engine
