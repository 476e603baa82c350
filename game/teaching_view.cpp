#include "game/teaching_view.h"

#include <cstdio>
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/animation/track_sampler.h"

namespace walker {
namespace {

constexpr float kLineHeight = 15.0f;
constexpr float kTextScale = 1.5f;
const glm::vec4 kTitle(1.0f, 0.85f, 0.5f, 1.0f);
const glm::vec4 kText(0.88f, 0.92f, 1.0f, 1.0f);
const glm::vec4 kStill(0.72f, 0.76f, 0.82f, 1.0f);  // bone names
const glm::vec4 kNote(0.62f, 0.8f, 0.95f, 1.0f);    // how to read the panel
constexpr float kPanelWidth = 375.0f;

}  // namespace

constexpr float TeachingView::kTimeScales[4];

void TeachingView::Load(std::shared_ptr<const engine::ModelData> model) {
  model_ = std::move(model);
  snapped_.Load(model_);
  snapped_.SetSampler(engine::SamplerKind::kReference);
  const engine::AnimatedModelData& skeleton = model_->skeleton;
  const size_t bones = skeleton.BoneCount();
  group_.assign(bones, -1);
  groupBone_.clear();
  groupBone_.reserve(bones);
  track_.assign(bones, -1);
  key_.assign(bones, -1);
  cursor_.assign(bones, 0);
  clip_ = -1;
}

void TeachingView::HandleKeys(const engine::InputState& input, bool* paused) {
  if (input.Pressed(engine::Key::kT)) active_ = !active_;
  if (!active_) return;
  if (input.Pressed(engine::Key::kM)) timeScale_ = (timeScale_ + 1) % 4;
  if (input.Pressed(engine::Key::kN)) {
    *paused = true;
    ++pendingSteps_;
  }
}

bool TeachingView::TakeStep() {
  if (pendingSteps_ == 0) return false;
  --pendingSteps_;
  return true;
}

void TeachingView::ChooseTracks(int clip) {
  clip_ = clip;
  std::fill(track_.begin(), track_.end(), -1);
  std::fill(key_.begin(), key_.end(), -1);
  std::fill(cursor_.begin(), cursor_.end(), 0u);
  std::fill(group_.begin(), group_.end(), -1);
  groupBone_.clear();
  const engine::AnimationData* data =
      clip >= 0 && clip < static_cast<int>(model_->skeleton.Animations().size())
          ? &model_->skeleton.Animations()[clip]
          : nullptr;
  if (!data) return;
  // A keyed track says more than a held one (a constant track is compiled to one key), and
  // rotation says the most about a bone's motion; ties keep the first channel.
  auto rank = [](const engine::AnimationTrack& track) {
    return (track.KeyCount() > 1 ? 2 : 0) +
           (track.target == engine::TrackTarget::kRotation ? 1 : 0);
  };
  for (size_t t = 0; t < data->tracks.size(); ++t) {
    const engine::AnimationTrack& track = data->tracks[t];
    if (track.bone >= track_.size() || track.KeyCount() == 0) continue;
    int32_t& chosen = track_[track.bone];
    if (chosen < 0 || rank(track) > rank(data->tracks[chosen])) chosen = static_cast<int32_t>(t);
  }
  // Bones whose shown tracks have the same key times always show the same key, time and u.
  for (size_t b = 0; b < track_.size(); ++b) {
    if (track_[b] < 0) continue;
    const engine::AnimationTrack& mine = data->tracks[track_[b]];
    for (size_t g = 0; g < groupBone_.size() && group_[b] < 0; ++g) {
      const engine::AnimationTrack& theirs = data->tracks[track_[groupBone_[g]]];
      if (mine.keyCount != theirs.keyCount) continue;
      const float* a = data->Times(mine);
      const float* c = data->Times(theirs);
      bool same = true;
      for (uint32_t k = 0; k < mine.keyCount && same; ++k) same = a[k] == c[k];
      if (same) group_[b] = static_cast<int32_t>(g);
    }
    if (group_[b] < 0) {
      group_[b] = static_cast<int32_t>(groupBone_.size());
      groupBone_.push_back(static_cast<int32_t>(b));
    }
  }
}

void TeachingView::Update(const engine::AnimatedModel& character) {
  if (!model_) return;
  const int clip = character.CurrentClip();
  if (clip != clip_) ChooseTracks(clip);
  time_ = character.CurrentTime();
  if (!active_) return;
  if (clip >= 0) {
    if (snapped_.CurrentClip() != clip) snapped_.Play(clip, character.Looping());
    snapped_.Seek(time_);
    const engine::AnimationData& data = model_->skeleton.Animations()[clip];
    for (size_t b = 0; b < track_.size(); ++b) {
      if (track_[b] < 0) continue;
      const engine::AnimationTrack& track = data.tracks[track_[b]];
      cursor_[b] = engine::FindKey(data.Times(track), static_cast<uint32_t>(track.KeyCount()),
                                   time_, cursor_[b]);
      key_[b] = static_cast<int32_t>(cursor_[b]);
    }
  } else {
    snapped_.Stop();
  }
  snapped_.SetParent(character.Parent());
  snapped_.UpdateAnimation();
}

float TeachingView::KeyTime(int bone) const {
  const int key = KeyIndex(bone);
  if (key < 0 || clip_ < 0) return 0.0f;
  const engine::AnimationData& data = model_->skeleton.Animations()[clip_];
  return data.Times(data.tracks[track_[bone]])[key];
}

glm::mat4 TeachingView::SnappedWorld(const glm::mat4& characterWorld) const {
  // Two body widths to the character's left (+X, as it faces +Z), in model units: on
  // the screen's left with the follow camera behind, away from the panel on the right.
  const float width = model_->boundsMax.x - model_->boundsMin.x;
  const float depth = model_->boundsMax.z - model_->boundsMin.z;
  const float side = 2.2f * std::max(width, depth);
  return characterWorld * glm::translate(glm::mat4(1.0f), glm::vec3(side, 0.0f, 0.0f));
}

// One pass over the key panel's rows: the measuring pass only moves down; the printing pass also
// prints each row that fits above `bottom`.
struct TeachingView::PanelRows {
  engine::TextOverlay& text;
  float x, bottom;
  bool print;
  float y = 14.0f;
  void Line(const char* content, const glm::vec4& colour, float indent = 0.0f) {
    if (print && y <= bottom) text.Print(x + 8 + indent, y, content, colour, kTextScale);
    y += kLineHeight;
  }
};

void TeachingView::AddText(engine::TextOverlay& text, int width, int height,
                           const engine::Camera& camera, const glm::mat4& characterWorld) {
  if (!active_ || !model_) return;
  AddHeadLabels(text, width, height, camera, characterWorld);
  AddKeyPanel(text, width, height);
}

void TeachingView::AddHeadLabels(engine::TextOverlay& text, int width, int height,
                                 const engine::Camera& camera,
                                 const glm::mat4& characterWorld) const {
  // Labels over both heads, projected from the top of the bind-pose bounds.
  const glm::mat4 viewProjection = camera.Projection() * camera.View();
  const glm::vec3 top(0.5f * (model_->boundsMin.x + model_->boundsMax.x), model_->boundsMax.y,
                      0.5f * (model_->boundsMin.z + model_->boundsMax.z));
  const glm::mat4 worlds[2] = {characterWorld, SnappedWorld(characterWorld)};
  const char* labels[2] = {"interpolated", "snapped (chapter)"};
  for (int i = 0; i < 2; ++i) {
    const glm::vec4 clip = viewProjection * worlds[i] * glm::vec4(top, 1.0f);
    if (clip.w <= 0.0f) continue;
    const float x = (0.5f + 0.5f * clip.x / clip.w) * width;
    const float y = (0.5f - 0.5f * clip.y / clip.w) * height - 24.0f;
    const float labelWidth = engine::TextOverlay::TextWidth(labels[i], kTextScale);
    text.Panel(x - 0.5f * labelWidth - 4, y - 3, labelWidth + 8, 16,
               glm::vec4(0.03f, 0.035f, 0.05f, 1.0f));
    text.Print(x - 0.5f * labelWidth, y, labels[i], kTitle, kTextScale);
  }
}

void TeachingView::AddKeyPanel(engine::TextOverlay& text, int width, int height) {
  // The panel on the right: clip, time scale, then one row per group of bones sharing key times,
  // each followed by its bones' names. Opaque, so the text reads the same over any scene.
  const float x = width - kPanelWidth - 8.0f;
  const float bottom = height - 8.0f - kLineHeight;
  // Two passes over the same rows: the first measures the panel's height, the second prints.
  PanelRows measure{text, x, bottom, false};
  AddKeyRows(measure);
  const float panelBottom = measure.y < bottom + kLineHeight ? measure.y : bottom + kLineHeight;
  text.Panel(x, 8.0f, kPanelWidth, panelBottom - 8.0f + 6.0f,
             glm::vec4(0.03f, 0.035f, 0.05f, 1.0f));
  PanelRows print{text, x, bottom, true};
  AddKeyRows(print);
}

void TeachingView::AddKeyRows(PanelRows& rows) {
  const engine::AnimatedModelData& skeleton = model_->skeleton;
  const engine::AnimationData* clip = clip_ >= 0 ? &skeleton.Animations()[clip_] : nullptr;
  std::snprintf(line_, sizeof(line_), "teaching view (T)   speed x%g", TimeScale());
  rows.Line(line_, kTitle);
  rows.Line("M slower   N single step   P resume", kNote);
  std::snprintf(line_, sizeof(line_), "clip %s   t = %.4f s of %.3f s",
                clip ? clip->name.c_str() : "(bind pose)", time_, clip ? clip->duration : 0.0f);
  rows.Line(line_, kText);
  rows.Line("key: the last key passed (index/count)", kNote);
  rows.Line("u: 0 at that key, 1 at the next one", kNote);
  for (size_t g = 0; clip && g < groupBone_.size(); ++g) {
    const int b = groupBone_[g];
    const engine::AnimationTrack& track = clip->tracks[track_[b]];
    const float* times = clip->Times(track);
    const int key = key_[b] < 0 ? 0 : key_[b];
    float u = 0.0f;
    if (static_cast<size_t>(key) + 1 < track.KeyCount()) {
      const float span = times[key + 1] - times[key];
      u = span > 0.0f ? (time_ - times[key]) / span : 0.0f;
      u = u < 0.0f ? 0.0f : (u > 1.0f ? 1.0f : u);
    }
    int members = 0;
    for (int32_t member : group_) members += member == static_cast<int32_t>(g);
    std::snprintf(line_, sizeof(line_), "key %d/%zu at %.3f s   u %.2f   %d bone%s", key,
                  track.KeyCount(), times[key], u, members, members == 1 ? "" : "s");
    rows.Line(line_, kText);
    AddBoneNames(rows, static_cast<int>(g), clip != nullptr);
  }
  const int bones = static_cast<int>(skeleton.BoneCount());
  bool still = !clip;
  for (int b = 0; b < bones && !still; ++b) still = group_[b] < 0;
  if (still) {
    rows.Line(clip ? "not animated by this clip:" : "bones:", kNote);
    AddBoneNames(rows, -1, clip != nullptr);
  }
}

void TeachingView::AddBoneNames(PanelRows& rows, int group, bool hasClip) {
  // The names of the bones in `group` (-1: the bones without tracks), wrapped to the panel.
  constexpr float kTextWidth = kPanelWidth - 24.0f;
  const engine::AnimatedModelData& skeleton = model_->skeleton;
  const int bones = static_cast<int>(skeleton.BoneCount());
  line_[0] = '\0';
  size_t used = 0;
  for (int b = 0; b < bones; ++b) {
    const int32_t g = b < static_cast<int>(group_.size()) && hasClip ? group_[b] : -1;
    if (g != group) continue;
    const char* name = skeleton.BoneNames()[b].c_str();
    char* end = line_ + used;
    const int written = std::snprintf(end, sizeof(line_) - used, "%s%s", used ? " " : "", name);
    if (written < 0 || used + written >= sizeof(line_) ||
        engine::TextOverlay::TextWidth(line_, kTextScale) > kTextWidth - 12.0f) {
      *end = '\0';
      if (used) rows.Line(line_, kStill, 12.0f);
      std::snprintf(line_, sizeof(line_), "%s", name);
      used = std::strlen(line_);
    } else {
      used += static_cast<size_t>(written);
    }
  }
  if (used) rows.Line(line_, kStill, 12.0f);
}

}  // namespace walker
