#pragma once
// InputScript: keys held over ranges of game time, for headless play and tests.
//
// Text form: "KEY:START-END[,KEY:START-END...]", times in seconds of game time, e.g.
// "W:0-2.0,Shift:1.0-2.0". A key is down in the steps whose start time t has START <= t < END. A
// range that begins and ends inside one step (a tap shorter than a step) holds no step start, so
// it is queued as one press instead, as a real key tapped between two polls is. Apply() writes
// every scripted key through the same SetKey() the keyboard uses, so scripted and real play take
// one path. Layout: a flat vector of ranges, parsed once; Apply() never allocates.

#include <string>
#include <vector>

#include "engine/input/input_state.h"

namespace engine {

struct KeyRange {
  Key key = Key::kW;
  double start = 0.0;
  double end = 0.0;
};

class InputScript {
 public:
  // Throws std::invalid_argument naming the bad entry and what is wrong with it.
  static InputScript Parse(const std::string& text);

  // For the step [stepStart, stepEnd): sets each scripted key to whether any of its ranges holds
  // stepStart, and queues a press for each range that lies inside the step without holding its
  // start. Keys the script never names are left alone, so a real keyboard can still drive them.
  void Apply(double stepStart, double stepEnd, InputState& input) const;
  // The state at one instant, with no taps: Apply(time, time, input).
  void Apply(double time, InputState& input) const { Apply(time, time, input); }

  const std::vector<KeyRange>& Ranges() const { return ranges_; }
  bool Empty() const { return ranges_.empty(); }
  double EndTime() const;

 private:
  std::vector<KeyRange> ranges_;
  std::vector<Key> keys_;  // the distinct keys named, in first-seen order
};

}  // namespace engine
