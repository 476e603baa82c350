#include "engine/input/input_script.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace engine {
namespace {

constexpr int kButtonCount = 3;
constexpr const char* kButtonNames[kButtonCount] = {"MouseLeft", "MouseRight", "MouseMiddle"};

bool SameName(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

bool ParseNumber(const std::string& text, double* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(*value);
}

bool ParseSeconds(const std::string& text, double* value) {
  return ParseNumber(text, value) && *value >= 0.0;
}

std::vector<std::string> Split(const std::string& entry, char separator) {
  std::vector<std::string> fields;
  size_t begin = 0;
  for (;;) {
    const size_t next = entry.find(separator, begin);
    fields.push_back(entry.substr(begin, next - begin));
    if (next == std::string::npos) return fields;
    begin = next + 1;
  }
}

std::string Trim(const std::string& text) {
  const size_t first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return std::string();
  return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

// An error message: "SOURCE: line N: 'ENTRY' PROBLEM" (no line for a one-line script).
struct Where {
  const std::string& source;
  int line;
  bool multiline;
  std::invalid_argument Error(const std::string& entry, const std::string& problem) const {
    std::string text = source + ": ";
    if (multiline) text += "line " + std::to_string(line) + ": ";
    return std::invalid_argument(text + "'" + entry + "' " + problem);
  }
};

template <typename Entry>
void SortByTime(std::vector<Entry>& entries) {
  std::stable_sort(entries.begin(), entries.end(),
                   [](const Entry& a, const Entry& b) { return a.time < b.time; });
}

// The entries whose time lies in [from, to), found in a vector sorted by time.
template <typename Entry>
auto InStep(const std::vector<Entry>& entries, double from, double to) {
  const auto before = [](const Entry& entry, double time) { return entry.time < time; };
  return std::make_pair(std::lower_bound(entries.begin(), entries.end(), from, before),
                        std::lower_bound(entries.begin(), entries.end(), to, before));
}

}  // namespace

InputScript InputScript::Parse(const std::string& text, const std::string& source) {
  InputScript script;
  const bool multiline = text.find('\n') != std::string::npos;
  int lineNumber = 0;
  std::istringstream lines(text);
  std::string line;
  bool any = false;
  while (std::getline(lines, line)) {
    ++lineNumber;
    const Where where{source, lineNumber, multiline};
    line = line.substr(0, line.find('#'));
    if (Trim(line).empty()) continue;
    const std::vector<std::string> entries = Split(line, ',');
    for (size_t e = 0; e < entries.size(); ++e) {
      const std::string entry = Trim(entries[e]);
      if (entry.empty()) {
        if (e + 1 == entries.size() && e > 0) break;  // a trailing comma
        throw where.Error(line, "has an empty entry");
      }
      any = true;
      const std::vector<std::string> fields = Split(entry, ':');
      const std::string& kind = fields[0];
      if (SameName(kind, "Mouse") || SameName(kind, "Wheel")) {
        const bool mouse = SameName(kind, "Mouse");
        double time = 0.0, x = 0.0, y = 0.0;
        if (fields.size() != (mouse ? 4u : 3u) || !ParseSeconds(fields[1], &time) ||
            !ParseNumber(fields[2], &x) || (mouse && !ParseNumber(fields[3], &y))) {
          throw where.Error(entry, mouse ? "is not Mouse:T:DX:DY (e.g. Mouse:1.25:-4:2)"
                                         : "is not Wheel:T:STEPS (e.g. Wheel:3.5:-1)");
        }
        if (mouse) {
          script.motions_.push_back({time, glm::vec2(float(x), float(y))});
        } else {
          script.wheels_.push_back({time, float(x)});
        }
        continue;
      }
      if (SameName(kind, "End")) {
        double time = 0.0;
        if (fields.size() != 2 || !ParseSeconds(fields[1], &time)) {
          throw where.Error(entry, "is not End:T (e.g. End:12.5)");
        }
        script.end_ = std::max(script.end_, time);
        continue;
      }
      if (SameName(kind, "Pad")) {
        double values[7] = {};
        bool good = fields.size() == 8 && ParseSeconds(fields[1], &values[0]);
        for (int i = 1; good && i < 7; ++i) good = ParseNumber(fields[i + 1], &values[i]);
        for (int i = 1; good && i < 5; ++i) good = std::fabs(values[i]) <= 1.0;
        for (int i = 5; good && i < 7; ++i) good = values[i] == 0.0 || values[i] == 1.0;
        if (!good) {
          throw where.Error(entry,
                            "is not Pad:T:LX:LY:RX:RY:RUN:ACTION (sticks in [-1, 1], buttons 0 or "
                            "1)");
        }
        GamepadChange change;
        change.time = values[0];
        change.state.connected = true;
        change.state.leftStick = glm::vec2(float(values[1]), float(values[2]));
        change.state.rightStick = glm::vec2(float(values[3]), float(values[4]));
        change.state.run = values[5] != 0.0;
        change.state.action = values[6] != 0.0;
        script.pads_.push_back(change);
        continue;
      }
      const std::vector<std::string> times =
          fields.size() == 2 ? Split(fields[1], '-') : std::vector<std::string>();
      if (times.size() != 2) throw where.Error(entry, "is not KEY:START-END");
      KeyRange range;
      for (int b = 0; b < kButtonCount; ++b) {
        if (SameName(kind, kButtonNames[b])) range.mouseButton = b;
      }
      if (range.mouseButton < 0 && !KeyFromName(kind, &range.key)) {
        throw where.Error(entry, "names an unknown key '" + kind + "'");
      }
      if (!ParseSeconds(times[0], &range.start) || !ParseSeconds(times[1], &range.end)) {
        throw where.Error(entry, "has bad times (expected seconds >= 0, e.g. W:0-2.5)");
      }
      if (range.end < range.start) throw where.Error(entry, "ends before it starts");
      script.ranges_.push_back(range);
      if (range.mouseButton >= 0) {
        if (std::find(script.buttons_.begin(), script.buttons_.end(), range.mouseButton) ==
            script.buttons_.end()) {
          script.buttons_.push_back(range.mouseButton);
        }
      } else if (std::find(script.keys_.begin(), script.keys_.end(), range.key) ==
                 script.keys_.end()) {
        script.keys_.push_back(range.key);
      }
    }
  }
  if (!any) throw std::invalid_argument(source + ": the input script is empty");
  SortByTime(script.motions_);
  SortByTime(script.wheels_);
  SortByTime(script.pads_);
  return script;
}

InputScript InputScript::FromArgument(const std::string& argument) {
  std::ifstream file(argument, std::ios::binary);
  if (!file) {
    if (argument.find(':') == std::string::npos) {
      throw std::invalid_argument("--input: '" + argument +
                                  "' is neither a readable file nor a script (KEY:START-END,...)");
    }
    return Parse(argument);
  }
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) throw std::invalid_argument(argument + ": cannot read the input file");
  // A record ends in a new line; a one-line file still reports its line numbers.
  std::string contents = text.str();
  if (contents.find('\n') == std::string::npos) contents += '\n';
  return Parse(contents, argument);
}

void InputScript::Apply(double stepStart, double stepEnd, InputState& input) const {
  constexpr int kControls = kKeyCount + kButtonCount;  // keys, then mouse buttons
  std::array<bool, kControls> down{}, tapped{};
  for (const KeyRange& range : ranges_) {
    const int control =
        range.mouseButton >= 0 ? kKeyCount + range.mouseButton : static_cast<int>(range.key);
    if (stepStart >= range.start && stepStart < range.end) down[control] = true;
    if (range.start > stepStart && range.end <= stepEnd && range.end > range.start) {
      tapped[control] = true;
    }
  }
  // A tap is a release and a press between two polls: one press, even for a held key.
  for (Key key : keys_) {
    const int control = static_cast<int>(key);
    if (tapped[control]) {
      input.SetKey(key, false);
      input.SetKey(key, true);
    }
    input.SetKey(key, down[control]);
  }
  for (int button : buttons_) {
    if (tapped[kKeyCount + button]) {
      input.SetMouseButton(button, false);
      input.SetMouseButton(button, true);
    }
    input.SetMouseButton(button, down[kKeyCount + button]);
  }
  if (stepEnd > stepStart) {
    for (auto [m, end] = InStep(motions_, stepStart, stepEnd); m != end; ++m) {
      input.AddMouseMotion(m->delta);
    }
    for (auto [w, end] = InStep(wheels_, stepStart, stepEnd); w != end; ++w)
      input.AddWheel(w->steps);
  }
  if (!pads_.empty()) {
    // The last change at or before this step, or a disconnected pad before the first.
    const double until = stepEnd > stepStart ? stepEnd : std::nextafter(stepStart, 1e300);
    const auto after = std::lower_bound(
        pads_.begin(), pads_.end(), until,
        [](const GamepadChange& change, double time) { return change.time < time; });
    input.Gamepad() = after == pads_.begin() ? GamepadState{} : std::prev(after)->state;
  }
}

double InputScript::EndTime() const {
  double end = end_;
  for (const KeyRange& range : ranges_) end = std::max(end, range.end);
  if (!motions_.empty()) end = std::max(end, motions_.back().time);
  if (!wheels_.empty()) end = std::max(end, wheels_.back().time);
  if (!pads_.empty()) end = std::max(end, pads_.back().time);
  return end;
}

}  // namespace engine
