#include "game/clip_roles.h"

#include <cctype>
#include <stdexcept>
#include <vector>

namespace walker {
namespace {

std::string Lower(const std::string& text) {
  std::string out = text;
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::vector<std::string> Words(const std::string& name) {
  std::vector<std::string> words;
  std::string word;
  for (char c : Lower(name)) {
    if (c >= 'a' && c <= 'z') {
      word += c;
    } else if (!word.empty()) {
      words.push_back(word);
      word.clear();
    }
  }
  if (!word.empty()) words.push_back(word);
  return words;
}

struct RoleWords {
  std::vector<std::string> stems;
  std::vector<std::string> suffixes;
};

RoleWords WordsOf(ClipRole role) {
  const std::vector<std::string> common = {"", "ing", "s", "cycle", "loop", "track", "anim"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> all = common;
    all.insert(all.end(), extra.begin(), extra.end());
    return all;
  };
  switch (role) {
    case ClipRole::kIdle:
      return {{"idle", "breathing"}, common};
    case ClipRole::kWalk:
      return {{"walk", "move"}, common};
    case ClipRole::kRun:
      return {{"run", "jog", "sprint"}, with({"ning", "ningtrack", "gging"})};
    case ClipRole::kJump:
      return {{"jump", "hop"}, with({"ping"})};
    case ClipRole::kWave:
      return {{"wave", "waving", "greet"}, common};
  }
  return {};
}

bool WordFits(const std::string& word, const RoleWords& role) {
  for (const std::string& stem : role.stems) {
    if (word.compare(0, stem.size(), stem) != 0) continue;
    const std::string rest = word.substr(stem.size());
    for (const std::string& suffix : role.suffixes) {
      if (rest == suffix) return true;
    }
  }
  return false;
}

std::string ClipList(const engine::AnimatedModelData& skeleton) {
  std::string list;
  for (const auto& clip : skeleton.Animations()) list += (list.empty() ? "" : ", ") + clip.name;
  return list.empty() ? "(none)" : list;
}

}  // namespace

int FindClipForRole(const engine::AnimatedModelData& skeleton, ClipRole role) {
  const RoleWords words = WordsOf(role);
  int best = -1;
  size_t bestWords = 0;
  for (size_t i = 0; i < skeleton.Animations().size(); ++i) {
    const std::vector<std::string> clipWords = Words(skeleton.Animations()[i].name);
    for (const std::string& word : clipWords) {
      // Of several fits, the name with the fewest words is the plainest ("Walk" over "Walk_Old").
      if (WordFits(word, words) && (best < 0 || clipWords.size() < bestWords)) {
        best = static_cast<int>(i);
        bestWords = clipWords.size();
      }
    }
  }
  return best;
}

int FindClipByName(const engine::AnimatedModelData& skeleton, const std::string& name) {
  const std::string wanted = Lower(name);
  for (size_t i = 0; i < skeleton.Animations().size(); ++i) {
    if (Lower(skeleton.Animations()[i].name) == wanted) return static_cast<int>(i);
  }
  return -1;
}

LocomotionClips ResolveLocomotionClips(const engine::AnimatedModelData& skeleton,
                                       const ClipOverrides& overrides) {
  auto pick = [&](const std::string& override, ClipRole role, const char* flag) {
    if (override.empty()) return FindClipForRole(skeleton, role);
    const int clip = FindClipByName(skeleton, override);
    if (clip < 0) {
      throw std::invalid_argument(
          std::string(flag) + " '" + override +
          "': the model has no such clip; its clips are: " + ClipList(skeleton));
    }
    return clip;
  };
  LocomotionClips clips;
  clips.idle = pick(overrides.idle, ClipRole::kIdle, "--idle-clip");
  clips.walk = pick(overrides.walk, ClipRole::kWalk, "--walk-clip");
  clips.run = pick(overrides.run, ClipRole::kRun, "--run-clip");
  clips.jump = FindClipForRole(skeleton, ClipRole::kJump);
  clips.wave = FindClipForRole(skeleton, ClipRole::kWave);
  return clips;
}

}  // namespace walker
