#pragma once
// Key: the keys the engine's games read, as a small dense enum so input state is a flat array.
//
// Layout: kCount entries, indexable as bool arrays. KeyFromName() maps script names ("W", "Shift",
// "Space", "Up", "F1", "1", "Minus", ...; case-insensitive) to keys; KeyName() is the inverse, for
// messages.

#include <string_view>

namespace engine {

enum class Key : int {
  kW,
  kA,
  kS,
  kD,
  kUp,
  kDown,
  kLeft,
  kRight,
  kShift,
  kSpace,
  kEscape,
  kP,
  kF1,
  kF12,
  k1,
  k2,
  k3,
  k4,
  kQ,
  kE,
  kC,
  kMinus,
  kEqual,
  kT,  // the teaching view and its slow-motion (M) and single-step (N) controls
  kM,
  kN,
  kG,  // wave
  kR,  // restart the collecting round
  k5,  // the foot IK view
  kCount
};

constexpr int kKeyCount = static_cast<int>(Key::kCount);

// False for an unknown name.
bool KeyFromName(std::string_view name, Key* key);
const char* KeyName(Key key);

}  // namespace engine
