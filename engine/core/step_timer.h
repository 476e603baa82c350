#pragma once
// StepTimer: turns wall-clock frame times into the game's update steps.
//
// Fixed-step mode (the default, 1/60 s) accumulates real time and hands out whole steps, so the
// simulation is independent of the frame rate. After a stall the catch-up is bounded: at most
// maxStepsPerFrame steps run and the rest of the lost time is dropped (runningSlowly is set), so a
// five-second pause neither runs 300 updates nor makes animations jump. Variable-step mode runs one
// update per frame with the measured time, clamped to maxStepsPerFrame fixed steps.

namespace engine {

struct StepTimerSettings {
  double targetElapsed = 1.0 / 60.0;  // seconds per fixed step
  bool fixedTimeStep = true;
  int maxStepsPerFrame = 5;  // bound on catch-up after a stall
};

class StepTimer {
 public:
  explicit StepTimer(const StepTimerSettings& settings = {}) : settings_(settings) {}

  // Accounts `realElapsed` seconds of wall time; returns how many updates to run now, each of
  // StepSeconds() length.
  int Advance(double realElapsed);

  double StepSeconds() const { return step_; }
  bool RunningSlowly() const { return runningSlowly_; }
  double Accumulated() const { return accumulator_; }  // time not yet simulated, fixed mode
  const StepTimerSettings& Settings() const { return settings_; }

 private:
  StepTimerSettings settings_;
  double accumulator_ = 0.0;
  double step_ = 0.0;
  bool runningSlowly_ = false;
};

}  // namespace engine
