#include "engine/input/keys.h"

#include <cctype>

namespace engine {
namespace {

struct KeyNameEntry {
  const char* name;
  Key key;
};

// The first name of each key is its canonical one; the others are accepted aliases.
constexpr KeyNameEntry kNames[] = {
    {"W", Key::kW},           {"A", Key::kA},
    {"S", Key::kS},           {"D", Key::kD},
    {"Up", Key::kUp},         {"Down", Key::kDown},
    {"Left", Key::kLeft},     {"Right", Key::kRight},
    {"Shift", Key::kShift},   {"Space", Key::kSpace},
    {"Escape", Key::kEscape}, {"Esc", Key::kEscape},
    {"P", Key::kP},           {"F1", Key::kF1},
    {"F12", Key::kF12},       {"1", Key::k1},
    {"2", Key::k2},           {"3", Key::k3},
    {"4", Key::k4},           {"Q", Key::kQ},
    {"E", Key::kE},           {"C", Key::kC},
    {"Minus", Key::kMinus},   {"Equal", Key::kEqual},
    {"T", Key::kT},           {"M", Key::kM},
    {"N", Key::kN},           {"LeftShift", Key::kShift},
    {"-", Key::kMinus},       {"Plus", Key::kEqual},
    {"=", Key::kEqual},       {"G", Key::kG},
    {"R", Key::kR},           {"5", Key::k5},
};

bool EqualNoCase(std::string_view a, const char* b) {
  size_t i = 0;
  for (; i < a.size() && b[i] != '\0'; ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i]))) {
      return false;
    }
  }
  return i == a.size() && b[i] == '\0';
}

}  // namespace

bool KeyFromName(std::string_view name, Key* key) {
  for (const KeyNameEntry& entry : kNames) {
    if (EqualNoCase(name, entry.name)) {
      *key = entry.key;
      return true;
    }
  }
  return false;
}

const char* KeyName(Key key) {
  for (const KeyNameEntry& entry : kNames) {
    if (entry.key == key) return entry.name;
  }
  return "?";
}

}  // namespace engine
