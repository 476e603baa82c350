#include "engine/animation/leg_finder.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "engine/animation/pose.h"

namespace engine {
namespace {

enum class Side { kNone, kLeft, kRight };
enum class Role { kNone, kThigh, kShin, kFoot };

bool StartsWith(const std::string& s, const std::string& prefix) {
  return s.size() >= prefix.size() && s.compare(0, prefix.size(), prefix) == 0;
}
bool Contains(const std::string& s, const char* part) {
  return s.find(part) != std::string::npos;
}

Role RoleOf(const std::string& core) {
  if (core.empty() || Contains(core, "toe") || Contains(core, "end") || Contains(core, "twist") ||
      Contains(core, "roll")) {
    return Role::kNone;
  }
  if (Contains(core, "thigh") || Contains(core, "upperleg") || Contains(core, "upleg") ||
      core == "hip" || core == "femur") {
    return Role::kThigh;
  }
  if (Contains(core, "shin") || Contains(core, "calf") || Contains(core, "lowerleg") ||
      Contains(core, "knee") || core == "leg" || core == "tibia") {
    return Role::kShin;
  }
  if (Contains(core, "foot") || Contains(core, "ankle")) return Role::kFoot;
  return Role::kNone;
}

// Lower case, after the last ':' or '|', without separators and a rig's usual prefix.
std::string Normalise(const std::string& name) {
  const size_t colon = name.find_last_of(":|");
  std::string s;
  for (size_t i = colon == std::string::npos ? 0 : colon + 1; i < name.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(name[i]);
    if (c == '_' || c == '.' || c == ' ' || c == '-') continue;
    s += static_cast<char>(std::tolower(c));
  }
  for (const char* prefix :
       {"mixamorig", "bip001", "bip01", "armature", "def", "bone", "jnt", "b"}) {
    // Only a prefix that leaves a side or a role behind ("b" before "lfoot", not in "back").
    const std::string p(prefix);
    if (StartsWith(s, p) && s.size() > p.size()) {
      const std::string rest = s.substr(p.size());
      if (RoleOf(rest) != Role::kNone || RoleOf(rest.substr(1)) != Role::kNone) return rest;
    }
  }
  return s;
}

// Splits a normalised name into its side and the rest.
Side SplitSide(const std::string& s, std::string* core) {
  for (const auto& [word, side] : {std::pair<const char*, Side>{"left", Side::kLeft},
                                   std::pair<const char*, Side>{"right", Side::kRight}}) {
    const size_t at = s.find(word);
    if (at != std::string::npos) {
      *core = s.substr(0, at) + s.substr(at + std::string(word).size());
      return side;
    }
  }
  if (s.size() > 1 && (s[0] == 'l' || s[0] == 'r') && RoleOf(s.substr(1)) != Role::kNone) {
    *core = s.substr(1);
    return s[0] == 'l' ? Side::kLeft : Side::kRight;
  }
  if (s.size() > 1 && (s.back() == 'l' || s.back() == 'r') &&
      RoleOf(s.substr(0, s.size() - 1)) != Role::kNone) {
    *core = s.substr(0, s.size() - 1);
    return s.back() == 'l' ? Side::kLeft : Side::kRight;
  }
  *core = s;
  return Side::kNone;
}

bool IsAncestor(const AnimatedModelData& skeleton, int ancestor, int bone) {
  for (int b = skeleton.BonesParent()[bone]; b >= 0; b = skeleton.BonesParent()[b]) {
    if (b == ancestor) return true;
  }
  return false;
}

int CommonAncestor(const AnimatedModelData& skeleton, int a, int b) {
  for (int x = skeleton.BonesParent()[a]; x >= 0; x = skeleton.BonesParent()[x]) {
    if (x == b || IsAncestor(skeleton, x, b)) return x;
  }
  return -1;
}

std::vector<glm::vec3> BindPositions(const AnimatedModelData& skeleton) {
  const size_t count = skeleton.BoneCount();
  std::vector<glm::mat4> local(count), absolute(count);
  PoseToMatrices(skeleton.BonesBindPose().data(), nullptr, count, local.data());
  LocalToAbsolute(skeleton.BonesParent().data(), local.data(), count, glm::mat4(1.0f),
                  absolute.data());
  std::vector<glm::vec3> positions(count);
  for (size_t i = 0; i < count; ++i) positions[i] = glm::vec3(absolute[i][3]);
  return positions;
}

// Both legs set: the pelvis is their thighs' common ancestor, which must exist.
LegSet Finish(const AnimatedModelData& skeleton, LegSet legs, const char* method) {
  if (legs.legs[0].thigh < 0 || legs.legs[1].thigh < 0) return LegSet{};
  legs.pelvis = CommonAncestor(skeleton, legs.legs[0].thigh, legs.legs[1].thigh);
  if (legs.pelvis < 0) return LegSet{};
  legs.method = method;
  return legs;
}

}  // namespace

LegSet FindLegsByName(const AnimatedModelData& skeleton) {
  const int count = static_cast<int>(skeleton.BoneCount());
  std::vector<Role> roles(count, Role::kNone);
  std::vector<Side> sides(count, Side::kNone);
  for (int i = 0; i < count; ++i) {
    std::string core;
    sides[i] = SplitSide(Normalise(skeleton.BoneNames()[i]), &core);
    if (sides[i] != Side::kNone) roles[i] = RoleOf(core);
  }
  LegSet legs;
  const Side order[2] = {Side::kLeft, Side::kRight};
  for (int leg = 0; leg < 2; ++leg) {
    LegChain& chain = legs.legs[leg];
    for (int t = 0; t < count && chain.foot < 0; ++t) {
      if (sides[t] != order[leg] || roles[t] != Role::kThigh) continue;
      for (int s = t + 1; s < count && chain.foot < 0; ++s) {
        if (sides[s] != order[leg] || roles[s] != Role::kShin || !IsAncestor(skeleton, t, s)) {
          continue;
        }
        for (int f = s + 1; f < count; ++f) {
          if (sides[f] == order[leg] && roles[f] == Role::kFoot && IsAncestor(skeleton, s, f)) {
            chain = LegChain{t, s, f};
            break;
          }
        }
      }
    }
    if (chain.foot < 0) return LegSet{};
  }
  return Finish(skeleton, legs, "names");
}

LegSet FindLegsByShape(const AnimatedModelData& skeleton) {
  const int count = static_cast<int>(skeleton.BoneCount());
  if (count < 7) return LegSet{};
  const std::vector<glm::vec3> position = BindPositions(skeleton);
  std::vector<bool> leaf(count, true);
  for (int i = 0; i < count; ++i) {
    if (skeleton.BonesParent()[i] >= 0) leaf[skeleton.BonesParent()[i]] = false;
  }
  std::vector<int> leaves;
  for (int i = 0; i < count; ++i) {
    if (leaf[i]) leaves.push_back(i);
  }
  std::sort(leaves.begin(), leaves.end(),
            [&](int a, int b) { return position[a].y < position[b].y; });
  if (leaves.size() < 2) return LegSet{};
  float low = position[0].y, high = position[0].y;
  for (const glm::vec3& p : position) {
    low = std::min(low, p.y);
    high = std::max(high, p.y);
  }
  const float span = high - low;
  // The lowest leaf, and the lowest on the other side of it (across x or z from the ancestor).
  const int first = leaves[0];
  for (size_t k = 1; k < leaves.size(); ++k) {
    const int second = leaves[k];
    const int pelvis = CommonAncestor(skeleton, first, second);
    if (pelvis < 0) continue;
    // Legs hang from well above their ends: a toe and a heel below one foot do not.
    if (position[pelvis].y - position[first].y < 0.25f * span) continue;
    LegSet legs;
    bool ok = true;
    for (int leg = 0; leg < 2 && ok; ++leg) {
      const int end = leg == 0 ? first : second;
      std::vector<int> chain;  // from below the pelvis down to the leaf
      for (int x = end; x != pelvis; x = skeleton.BonesParent()[x]) chain.push_back(x);
      std::reverse(chain.begin(), chain.end());
      // The thigh: the first bone of the chain away from the pelvis (a zero-length hip bone
      // before it is skipped).
      size_t thigh = 0;
      while (thigh + 1 < chain.size() &&
             glm::length(position[chain[thigh]] - position[pelvis]) < 1e-4f) {
        ++thigh;
      }
      const float top = position[chain[thigh]].y, bottom = position[end].y;
      const float height = top - bottom;
      if (!(height > 0.0f) || chain.size() < thigh + 3) {
        ok = false;
        break;
      }
      auto nearest = [&](float y, size_t from, size_t to) {
        size_t best = from;
        for (size_t i = from; i < to; ++i) {
          if (std::abs(position[chain[i]].y - y) < std::abs(position[chain[best]].y - y)) best = i;
        }
        return best;
      };
      const size_t foot = nearest(bottom + 0.1f * height, thigh + 2, chain.size());
      const size_t shin = nearest(bottom + 0.5f * height, thigh + 1, foot);
      legs.legs[leg] = LegChain{chain[thigh], chain[shin], chain[foot]};
    }
    if (!ok) continue;
    if (position[legs.legs[0].foot].x < position[legs.legs[1].foot].x) {
      std::swap(legs.legs[0], legs.legs[1]);
    }
    return Finish(skeleton, legs, "shape");
  }
  return LegSet{};
}

LegSet FindLegs(const AnimatedModelData& skeleton) {
  LegSet legs = FindLegsByName(skeleton);
  return legs.Found() ? legs : FindLegsByShape(skeleton);
}

LegSet LegsFromNames(const AnimatedModelData& skeleton, const std::string& spec) {
  auto boneIndex = [&](const std::string& name) {
    for (size_t i = 0; i < skeleton.BoneNames().size(); ++i) {
      if (skeleton.BoneNames()[i] == name) return static_cast<int>(i);
    }
    throw std::invalid_argument("no bone named '" + name + "'");
  };
  LegSet legs;
  const size_t semicolon = spec.find(';');
  if (semicolon == std::string::npos || spec.find(';', semicolon + 1) != std::string::npos) {
    throw std::invalid_argument("'" + spec + "' is not THIGH,SHIN,FOOT;THIGH,SHIN,FOOT");
  }
  for (int leg = 0; leg < 2; ++leg) {
    const std::string part = leg == 0 ? spec.substr(0, semicolon) : spec.substr(semicolon + 1);
    const size_t a = part.find(','), b = a == std::string::npos ? a : part.find(',', a + 1);
    if (b == std::string::npos || part.find(',', b + 1) != std::string::npos) {
      throw std::invalid_argument("'" + part + "' is not THIGH,SHIN,FOOT");
    }
    LegChain& chain = legs.legs[leg];
    chain.thigh = boneIndex(part.substr(0, a));
    chain.shin = boneIndex(part.substr(a + 1, b - a - 1));
    chain.foot = boneIndex(part.substr(b + 1));
    if (!IsAncestor(skeleton, chain.thigh, chain.shin) ||
        !IsAncestor(skeleton, chain.shin, chain.foot)) {
      throw std::invalid_argument(
          "in '" + part + "' the bones do not hang one below the other (thigh, shin, foot)");
    }
  }
  legs = Finish(skeleton, legs, "flags");
  if (!legs.Found()) throw std::invalid_argument("the two legs in '" + spec + "' share no pelvis");
  return legs;
}

std::string DescribeLegs(const AnimatedModelData& skeleton, const LegSet& legs) {
  if (!legs.Found()) return "no legs";
  std::string text;
  for (const LegChain& chain : legs.legs) {
    text += skeleton.BoneNames()[chain.thigh] + " > " + skeleton.BoneNames()[chain.shin] + " > " +
            skeleton.BoneNames()[chain.foot] + "; ";
  }
  return text + "pelvis " + skeleton.BoneNames()[legs.pelvis] + ", by " + legs.method;
}

}  // namespace engine
