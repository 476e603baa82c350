#pragma once
// HeroClips: the character's animation clips, authored as curves and sampled into keys.
//
// A clip is a list of key times and one full pose per key; the writer turns the poses of the
// clip's joints into glTF channels (rotation for each joint, translation for the hips) with LINEAR
// interpolation. Looping clips (idle, walk, run) end on a copy of their first key. Walk and run
// are in place: the planted foot moves backwards relative to the hips at exactly ground_speed
// (metres per second), so a game that moves the character at that speed shows no foot sliding.
// Legs are posed by two-bone IK towards authored foot targets, so planted feet stay put.

#include <string>
#include <vector>

#include "hero_skeleton.h"

namespace herogen {

struct Clip {
  std::string name;
  float duration = 0.0f;
  float ground_speed = 0.0f;  // metres per second the game should move the character
  bool looping = false;
  std::vector<int> joints;   // joints with rotation channels, in skeleton order
  bool moves_hips = true;    // whether the hips get a translation channel
  std::vector<float> times;  // ascending, first 0, last = duration
  std::vector<Pose> poses;   // one per time
};

// idle, walk, run, jump, wave (in that order).
std::vector<Clip> AuthorClips();

}  // namespace herogen
