#include "engine/input/input_script.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace engine {
namespace {

bool ParseSeconds(const std::string& text, double* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(*value) && *value >= 0.0;
}

}  // namespace

InputScript InputScript::Parse(const std::string& text) {
  InputScript script;
  size_t begin = 0;
  while (begin <= text.size()) {
    size_t comma = text.find(',', begin);
    if (comma == std::string::npos) comma = text.size();
    const std::string entry = text.substr(begin, comma - begin);
    begin = comma + 1;
    if (entry.empty()) {
      if (comma == text.size() && !script.ranges_.empty()) break;  // a trailing comma
      throw std::invalid_argument("--input: empty entry in '" + text + "'");
    }
    const size_t colon = entry.rfind(':');
    const size_t dash = colon == std::string::npos ? std::string::npos : entry.find('-', colon);
    if (colon == std::string::npos || dash == std::string::npos) {
      throw std::invalid_argument("--input: '" + entry + "' is not KEY:START-END");
    }
    KeyRange range;
    if (!KeyFromName(entry.substr(0, colon), &range.key)) {
      throw std::invalid_argument("--input: unknown key '" + entry.substr(0, colon) + "' in '" +
                                  entry + "'");
    }
    if (!ParseSeconds(entry.substr(colon + 1, dash - colon - 1), &range.start) ||
        !ParseSeconds(entry.substr(dash + 1), &range.end)) {
      throw std::invalid_argument("--input: bad times in '" + entry +
                                  "' (expected seconds >= 0, e.g. W:0-2.5)");
    }
    if (range.end < range.start) {
      throw std::invalid_argument("--input: '" + entry + "' ends before it starts");
    }
    script.ranges_.push_back(range);
    if (std::find(script.keys_.begin(), script.keys_.end(), range.key) == script.keys_.end()) {
      script.keys_.push_back(range.key);
    }
    if (comma == text.size()) break;
  }
  return script;
}

void InputScript::Apply(double stepStart, double stepEnd, InputState& input) const {
  for (Key key : keys_) {
    bool down = false;
    bool tapped = false;
    for (const KeyRange& range : ranges_) {
      if (range.key != key) continue;
      if (stepStart >= range.start && stepStart < range.end) down = true;
      if (range.start > stepStart && range.end <= stepEnd && range.end > range.start) tapped = true;
    }
    if (tapped) input.SetKey(key, true);  // down and up again before the step: one press
    input.SetKey(key, down);
  }
}

double InputScript::EndTime() const {
  double end = 0.0;
  for (const KeyRange& range : ranges_) end = std::max(end, range.end);
  return end;
}

}  // namespace engine
