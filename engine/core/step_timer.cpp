#include "engine/core/step_timer.h"

#include <algorithm>
#include <cmath>

namespace engine {

int StepTimer::Advance(double realElapsed) {
  if (!(realElapsed > 0.0)) realElapsed = 0.0;  // clock hiccups and NaN never run time backwards
  const double target = settings_.targetElapsed;
  const double maxCatchUp = target * settings_.maxStepsPerFrame;
  if (!settings_.fixedTimeStep) {
    runningSlowly_ = realElapsed > maxCatchUp;
    step_ = std::min(realElapsed, maxCatchUp);
    return step_ > 0.0 ? 1 : 0;
  }
  step_ = target;
  accumulator_ += realElapsed;
  runningSlowly_ = false;
  if (accumulator_ > maxCatchUp) {
    accumulator_ = maxCatchUp;
    runningSlowly_ = true;
  }
  // A tiny tolerance keeps 1/60 s frames from alternating between 0 and 2 steps through rounding.
  const int steps = static_cast<int>(std::floor((accumulator_ + target * 1e-6) / target));
  accumulator_ = std::max(0.0, accumulator_ - steps * target);
  return steps;
}

}  // namespace engine
