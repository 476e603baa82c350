#pragma once
// TeachingView: the in-game lesson overlay, toggled with T.
//
// While it is on it shows, next to the character:
//   - a twin that plays the same clip at the same time through the chapter's snapped keyframe
//     sampling (ReferenceSampler), beside the interpolated character, so the difference is seen;
//   - a panel with each bone's current key index, that key's time and how far playback is towards
//     the next key (u in [0, 1)); bones whose tracks share one run of key times (most exporters
//     key every bone together) share one row, followed by their names;
//   - slow motion (M cycles x1, x1/2, x1/4, x1/10) and single step (N pauses and advances one
//     update; P resumes).
// Layout: per-bone chosen track, key cursor and key-time group arrays are sized at Load(); the twin
// is an AnimatedModel owned here and updated by hand (it is not a game component). Update and Draw
// work on those arrays and a fixed text buffer: no allocation per frame.
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "engine/animation/animated_model.h"
#include "engine/content/model_data.h"
#include "engine/graphics/camera.h"
#include "engine/graphics/text_overlay.h"
#include "engine/input/input_state.h"

namespace walker {

class TeachingView {
 public:
  TeachingView() : snapped_(nullptr) {}

  void Load(std::shared_ptr<const engine::ModelData> model);

  // T toggles the view; with it on, M cycles the time scale and N pauses (through `paused`) and
  // queues one step.
  void HandleKeys(const engine::InputState& input, bool* paused);

  bool Active() const { return active_; }
  // The factor on each update's elapsed time: 1 while the view is off.
  float TimeScale() const { return active_ ? kTimeScales[timeScale_] : 1.0f; }
  // True once for each queued single step.
  bool TakeStep();

  // After the character's animation update: the twin follows its clip and time, and each bone's
  // key cursor moves to the current time.
  void Update(const engine::AnimatedModel& character);

  const engine::AnimatedModel& Snapped() const { return snapped_; }
  // Where the twin stands: beside the character, in the character's own frame.
  glm::mat4 SnappedWorld(const glm::mat4& characterWorld) const;

  // The panel and the two labels, added to `text` (the caller draws it).
  void AddText(engine::TextOverlay& text, int width, int height, const engine::Camera& camera,
               const glm::mat4& characterWorld);

  // Per bone of the current clip: the key index of the track shown for it (rotation when the bone
  // has one), or -1 when the bone is not animated. For tests.
  int KeyIndex(int bone) const { return bone >= 0 && bone < int(key_.size()) ? key_[bone] : -1; }
  float KeyTime(int bone) const;
  // The panel's rows: groups of bones whose shown tracks share key times, and each bone's group
  // (-1 when the clip does not animate it). For tests.
  int GroupCount() const { return static_cast<int>(groupBone_.size()); }
  int Group(int bone) const { return bone >= 0 && bone < int(group_.size()) ? group_[bone] : -1; }

  static constexpr float kTimeScales[4] = {1.0f, 0.5f, 0.25f, 0.1f};

 private:
  struct PanelRows;  // one pass over the key panel's rows
  void ChooseTracks(int clip);
  void AddHeadLabels(engine::TextOverlay& text, int width, int height, const engine::Camera& camera,
                     const glm::mat4& characterWorld) const;
  void AddKeyPanel(engine::TextOverlay& text, int width, int height);
  void AddKeyRows(PanelRows& rows);
  void AddBoneNames(PanelRows& rows, int group, bool hasClip);

  std::shared_ptr<const engine::ModelData> model_;
  engine::AnimatedModel snapped_;
  bool active_ = false;
  int timeScale_ = 0;
  int pendingSteps_ = 0;
  int clip_ = -1;
  float time_ = 0.0f;
  std::vector<int32_t> group_;      // per bone: its key-time group, -1 when not animated
  std::vector<int32_t> groupBone_;  // per group: its first bone (whose track the row shows)
  std::vector<int32_t> track_;      // per bone: index into the clip's tracks, -1 for none
  std::vector<int32_t> key_;        // per bone: current key of that track
  std::vector<uint32_t> cursor_;    // per bone: search hint, the last key found
  char line_[512] = {};
};

}  // namespace walker
