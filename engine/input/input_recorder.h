#pragma once
// InputRecorder: `--record FILE`, what the player did, written as an InputScript that `--input
// FILE` replays step for step.
//
// Record() is called once per update step with the InputState as that step consumes it (after
// every source has written to it, before EndStep()). A key or mouse button held over steps becomes
// a KEY:START-END range and a press its hold does not explain (a tap inside one frame, or a release
// and press between two polls) becomes a range inside its step. The step's mouse motion and wheel,
// when the game takes them, become Mouse and Wheel entries, and every change of the gamepad a Pad
// entry. Each time is a quarter step inside the step it belongs to, so rounding in the text never
// moves it into a neighbour. Entries are written as they close (a range when it is released),
// through a StagedFile, so the file appears only when Close() finishes it. Record() does not
// allocate.

#include <array>
#include <string>

#include "engine/core/staged_file.h"
#include "engine/input/input_state.h"

namespace engine {

class InputRecorder {
 public:
  // Throws std::runtime_error naming the file when it cannot be created. `note`, when given, is
  // written as a comment line under the header (the game names the flags it was played with).
  void Open(const std::string& path, const std::string& note = std::string());
  bool IsOpen() const { return file_.IsOpen(); }
  // The step [stepStart, stepEnd). `mouseToGame` is false while a UI panel takes the mouse: its
  // motion and wheel then moved nothing in the game, and are left out.
  void Record(double stepStart, double stepEnd, const InputState& input, bool mouseToGame);
  // Ends the ranges still held at `endTime` (the last step's end) and moves the file into place.
  void Close(double endTime);

 private:
  static constexpr int kButtonCount = 3;
  static constexpr int kControls = kKeyCount + kButtonCount;  // keys, then mouse buttons
  void WriteRange(int control, double start, double end);

  StagedFile file_;
  std::array<double, kControls> heldSince_{};  // < 0 when the control is up
  GamepadState pad_;
  double step_ = 1.0 / 60.0;
};

}  // namespace engine
