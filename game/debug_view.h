#pragma once
// DebugView: the game's debug views, and the one table that names them for every place that does:
// the --view flag, the number keys, the status line, the panel's buttons and the F1 help.
//
// Layout: the enum in key order (view k is toggled by key k, kNone is the shaded picture), and a
// constexpr table indexed by the enum's value.

#include <string>

namespace walker {

enum class DebugView { kNone, kSkeleton, kWeights, kBindPose, kWireframe, kFootIk };
constexpr int kDebugViewCount = 6;

struct DebugViewInfo {
  const char* key;    // the number key that toggles it ("" for kNone)
  const char* flag;   // its --view name ("" for kNone)
  const char* label;  // the status line's and the panel's name
  const char* help;   // what it shows, for the F1 help and --help
};

constexpr DebugViewInfo kDebugViews[kDebugViewCount] = {
    {"", "", "shaded", ""},
    {"1", "skeleton", "skeleton", "skeleton overlay"},
    {"2", "weights", "weights", "skin-weight heatmap"},
    {"3", "bind", "bind pose", "bind pose"},
    {"4", "wireframe", "wireframe", "wireframe"},
    {"5", "ik", "foot IK", "foot IK: ground rays, targets, knee planes"},
};

inline const DebugViewInfo& Info(DebugView view) {
  return kDebugViews[static_cast<int>(view)];
}

// The view a --view name names; false when none does.
bool DebugViewFromFlag(const std::string& flag, DebugView* view);
// "skeleton, weights, bind, wireframe or ik", for messages and --help.
std::string DebugViewFlags(const char* separator = ", ", const char* last = " or ");

}  // namespace walker
