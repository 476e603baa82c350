#include "game/debug_view.h"

namespace walker {

bool DebugViewFromFlag(const std::string& flag, DebugView* view) {
  for (int i = 1; i < kDebugViewCount; ++i) {
    if (flag == kDebugViews[i].flag) {
      *view = static_cast<DebugView>(i);
      return true;
    }
  }
  return false;
}

std::string DebugViewFlags(const char* separator, const char* last) {
  std::string text;
  for (int i = 1; i < kDebugViewCount; ++i) {
    if (i > 1) text += i + 1 == kDebugViewCount ? last : separator;
    text += kDebugViews[i].flag;
  }
  return text;
}

}  // namespace walker
