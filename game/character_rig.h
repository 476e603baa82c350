#pragma once
// CharacterRig: the hero's set-up, from its file to a character that animates.
//
// Load() reads the model (the default hero, a .model or a source file; --teach-keys thins the
// game's own copy), checks it fits the palette, brings it to a human size, resolves the gait clips
// and their ground speeds, and binds the AnimatedModel component the game added: posed on a fixed
// clip for --clip/--time, else driven by Locomotion. BindFootIk() then finds the legs and makes
// the foot IK the model's PoseSolver. Layout: the model's shared data, its scale and lift into the
// world, the blob shadow's bone, the tuning, the clips, and the Locomotion and FootIk that act on
// the component, and the clip browser's clip and speed; all resolved at load, so the per-frame
// calls only read them.
#include <memory>

#include <glm/glm.hpp>

#include "engine/animation/animated_model.h"
#include "engine/animation/foot_ik.h"
#include "engine/animation/ground_query.h"
#include "engine/content/content_manager.h"
#include "game/character_controller.h"
#include "game/clip_roles.h"
#include "game/locomotion.h"
#include "game/model_source.h"
#include "game/options.h"

namespace walker {

class CharacterRig {
 public:
  // Loads the model that `options` name and binds `animation` to it; throws with the model's name
  // on a bad clip name or a skeleton larger than the palette.
  void Load(const Options& options, engine::ContentManager& content,
            engine::AnimatedModel* animation);
  // Finds the legs (--ik-legs names them, else by name or shape) and puts the feet on `ground`;
  // without legs the hero plays without IK, with a warning. `world` is the hero's start.
  void BindFootIk(const Options& options, const engine::GroundQuery* ground,
                  const glm::mat4& world);

  // The character's model-to-world matrix at `position` facing `heading` (radians about +Y).
  glm::mat4 World(const glm::vec3& position, float heading) const;

  const CharacterModel& Model() const { return model_; }
  const engine::ModelData& Data() const { return *model_.data; }
  const engine::AnimatedModelData& Skeleton() const { return model_.data->skeleton; }
  const char* Name() const { return model_.sourceName.c_str(); }
  // The bind pose's height in metres.
  float Height() const { return (model_.data->boundsMax.y - model_.data->boundsMin.y) * scale_; }
  bool Posing() const { return posing_; }  // --clip/--time: a fixed clip, no gameplay
  int PelvisBone() const { return pelvisBone_; }
  float PelvisRestHeight() const { return pelvisRestHeight_; }
  const MovementTuning& Tuning() const { return tuning_; }

  bool Loaded() const { return animation_ != nullptr; }  // false when Load() threw early
  engine::AnimatedModel& Animation() { return *animation_; }
  const engine::AnimatedModel& Animation() const { return *animation_; }
  Locomotion& Gaits() { return locomotion_; }
  const Locomotion& Gaits() const { return locomotion_; }
  engine::FootIk& FootPlacement() { return footIk_; }
  const engine::FootIk& FootPlacement() const { return footIk_; }
  const LocomotionClips& Clips() const { return clips_; }

  // The clip browser: plays `clip` in place (the controller stands still); -1 returns to the gaits.
  // Not while posing.
  void Browse(int clip);
  int BrowsedClip() const { return browsedClip_; }  // -1: gameplay
  float BrowseSpeed() const { return browseSpeed_; }
  void SetBrowseSpeed(float speed) { browseSpeed_ = speed; }
  const char* ModeName() const;  // "pose", "browse" or the gait

 private:
  void ReadModel(const Options& options, engine::ContentManager& content);
  void MeasureGroundSpeeds();
  void PoseOnClip(const Options& options);  // --clip/--time
  void FindPelvis();

  CharacterModel model_;
  float scale_ = 1.0f;  // model units to metres
  float lift_ = 0.0f;   // puts the bind pose's lowest point on the ground
  int pelvisBone_ = 0;  // the bone the blob shadow follows
  float pelvisRestHeight_ = 0.0f;
  bool posing_ = false;
  engine::AnimatedModel* animation_ = nullptr;  // a component of the game, which owns it
  MovementTuning tuning_;
  LocomotionClips clips_;
  Locomotion locomotion_;
  engine::FootIk footIk_;  // run inside the hero's update (its PoseSolver) once bound
  int browsedClip_ = -1;
  float browseSpeed_ = 1.0f;
};

}  // namespace walker
