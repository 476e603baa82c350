#pragma once
// Leg finding: which bones of a skeleton are each leg's thigh, shin and foot, and which bone is
// the pelvis both legs hang from, for foot IK.
//
// By name: a bone's name is lower-cased, stripped of a namespace ("mixamorig:"), a common rig
// prefix (bip01, def, armature...) and separators, and split into a side (left/right, a leading
// or trailing l/r) and a role: thigh (thigh, upper leg, upleg, hip), shin (shin, calf, lower leg,
// knee, or mixamo's bare "leg") or foot (foot, ankle). Toe bones are never a foot. Each side's
// chain is the first thigh with a shin below it and a foot below that; other bones may sit between
// them. By shape, when the names give nothing: the lowest leaf of the bind pose and the next lowest
// whose common ancestor with it hangs a quarter of the skeleton's height above it, each chain from
// their common ancestor down; along each chain the shin is the joint nearest half the leg's height
// and the foot the joint nearest a tenth of it above the lowest point. By explicit names (a
// command-line flag) for rigs both searches miss. The pelvis is the lowest common ancestor of the
// two thighs. Set-up time only: it allocates and compares strings.

#include <string>

#include "engine/content/animated_model_data.h"

namespace engine {

struct LegChain {
  int thigh = -1, shin = -1, foot = -1;
};

struct LegSet {
  LegChain legs[2];  // left, right (as named; by shape, the one on +x first)
  int pelvis = -1;
  std::string method;  // "names", "shape" or "flags"; empty when none was found

  bool Found() const { return pelvis >= 0; }
};

// By name, then by shape; Found() is false when neither gives two legs.
LegSet FindLegs(const AnimatedModelData& skeleton);
LegSet FindLegsByName(const AnimatedModelData& skeleton);
LegSet FindLegsByShape(const AnimatedModelData& skeleton);
// Two chains named "THIGH,SHIN,FOOT;THIGH,SHIN,FOOT" (exact bone names). Throws
// std::invalid_argument naming the bone or the problem when a name is unknown or the bones do not
// hang one below the other.
LegSet LegsFromNames(const AnimatedModelData& skeleton, const std::string& spec);

// "thigh_l > shin_l > foot_l; ... (pelvis hips, by names)", for the log.
std::string DescribeLegs(const AnimatedModelData& skeleton, const LegSet& legs);

}  // namespace engine
