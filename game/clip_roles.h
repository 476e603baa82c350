#pragma once
// Clip roles: which of a model's clips is its idle, walk, run, jump and wave, found by name.
//
// Names are matched case-insensitively, word by word (words split at anything but letters): a word
// matches a role when it is one of the role's stems ("walk", "move"; "run", "jog", "sprint"; ...)
// followed by nothing or a common suffix ("ing", "s", "cycle", "loop", "track"; "ning" for run), so
// Robot_Walking, IdleTrack, RunTrack and 1_idle match and Robot_WalkJump does not count as a walk.
// Overrides name a clip exactly (case-insensitive). Runs once at load time.

#include <string>

#include "engine/content/animated_model_data.h"

namespace walker {

enum class ClipRole { kIdle, kWalk, kRun, kJump, kWave };

// -1 when no clip fits.
int FindClipForRole(const engine::AnimatedModelData& skeleton, ClipRole role);
// -1 when no clip has that name.
int FindClipByName(const engine::AnimatedModelData& skeleton, const std::string& name);

struct ClipOverrides {
  std::string idle, walk, run;
};

struct LocomotionClips {
  int idle = -1, walk = -1, run = -1, jump = -1, wave = -1;
};

// Finds every role; an override that names no clip throws std::invalid_argument listing the clips.
LocomotionClips ResolveLocomotionClips(const engine::AnimatedModelData& skeleton,
                                       const ClipOverrides& overrides);

}  // namespace walker
