#pragma once
// Locomotion: drives an AnimatedModel's clips from the character's ground speed.
//
// The gait (idle, walk or run) follows the speed, with thresholds halfway between the clips'
// ground speeds; a gait change cross-fades to the new clip. While walking or running the playback
// rate is speed / clip ground speed, so the feet keep pace with the ground and do not slide. The
// jump's phases drive the jump clip on the whole body: its first fifth plays over the take-off,
// the part up to three quarters over the flight (held there while a fall lasts longer), and the
// rest over the landing, then the gait fades back in. A fall off an edge enters the clip at its
// flight. The wave plays on the upper body while moving, through a per-bone mask whose weight
// ramps in and out, or on the whole body when standing, returning to the gait at its end. A model
// without locomotion clips plays its first clip. Indices and the mask are resolved once in Bind();
// Update() never allocates or looks names up.

#include <vector>

#include "engine/animation/animated_model.h"
#include "game/character_controller.h"
#include "game/clip_roles.h"

namespace walker {

enum class Gait { kFirstClip, kIdle, kWalk, kRun, kAction, kJump };

const char* GaitName(Gait gait);

struct ClipWeight {
  int clip = -1;
  float weight = 0.0f;
};

class Locomotion {
 public:
  // walkSpeed and runSpeed are the clips' ground speeds in world metres per second.
  void Bind(engine::AnimatedModel* model, const LocomotionClips& clips, float walkSpeed,
            float runSpeed, std::vector<float> upperBodyMask);

  // Call before the model's Update each step. `phaseLength` is how long the jump's phase is
  // expected to last (CharacterController::PhaseLength).
  void Update(float groundSpeed, JumpPhase phase, float phaseLength, bool wavePressed);

  // After something else drove the model (the clip browser), fade back to the gait's clip.
  void Resume() { resume_ = true; }

  Gait CurrentGait() const { return gait_; }

 private:
  Gait GaitForSpeed(float speed) const;
  int ClipFor(Gait gait) const;
  void StartWave(float groundSpeed);
  // Plays the jump clip through `phase`; false when the model has no jump clip.
  bool DriveJump(JumpPhase phase, float phaseLength);

  engine::AnimatedModel* model_ = nullptr;
  LocomotionClips clips_;
  float walkSpeed_ = 1.4f, runSpeed_ = 3.5f;
  std::vector<float> upperBodyMask_;
  Gait gait_ = Gait::kFirstClip;
  int actionClip_ = -1;
  bool layerPlaying_ = false;
  bool resume_ = false;
};

// The clips that shape a model's pose now, with their weights (at most three: the clip, the one
// it fades from, and the layer). Returns how many were written.
int ActiveClips(const engine::AnimatedModel& model, ClipWeight out[3]);

// Upper-body mask root: the first bone named like a chest, else a spine, else a torso; -1 if none.
int FindUpperBodyBone(const engine::AnimatedModelData& skeleton);
// Bones named like feet, toes or ankles, for stride estimates.
std::vector<int32_t> FindFootBones(const engine::AnimatedModelData& skeleton);

// A clip's ground speed in model units per second, from its feet, or `fallback` when the clip is
// missing or the estimate is implausible (below a tenth or above five times `fallback`).
float EstimateGroundSpeed(const engine::PoseRig& rig, int clip, float fallback);

}  // namespace walker
