#pragma once
// GameTime: the time of one Update or Draw call, as XNA's class of the same name.
//
// elapsed is the step being simulated (the fixed step, or the measured frame time in variable-step
// mode); total is the game time simulated so far. Both are seconds as double, so a long session
// does not lose precision. Everything that moves reads these, never frame counts.

namespace engine {

struct GameTime {
  double elapsed = 0.0;
  double total = 0.0;
  bool runningSlowly = false;  // the loop had to drop time to catch up after a stall

  float ElapsedSeconds() const { return static_cast<float>(elapsed); }
};

}  // namespace engine
