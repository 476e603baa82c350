#include "game/teaching_view.h"

#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/animation/track_sampler.h"

namespace walker {
namespace {

constexpr float kLineHeight = 15.0f;
constexpr float kTextScale = 1.5f;
const glm::vec4 kTitle(1.0f, 0.85f, 0.5f, 1.0f);
const glm::vec4 kText(0.88f, 0.92f, 1.0f, 1.0f);
const glm::vec4 kStill(0.55f, 0.6f, 0.68f, 1.0f);

}  // namespace

constexpr float TeachingView::kTimeScales[4];

void TeachingView::Load(std::shared_ptr<const engine::ModelData> model) {
  model_ = std::move(model);
  snapped_.Load(model_);
  snapped_.SetSampler(engine::SamplerKind::kReference);
  const engine::AnimatedModelData& skeleton = model_->skeleton;
  const size_t bones = skeleton.BoneCount();
  depth_.assign(bones, 0);
  for (size_t i = 0; i < bones; ++i) {
    const int32_t parent = skeleton.bonesParent[i];
    if (parent >= 0 && static_cast<size_t>(parent) < i) depth_[i] = depth_[parent] + 1;
  }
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
  const engine::AnimationData* data =
      clip >= 0 && clip < static_cast<int>(model_->skeleton.animations.size())
          ? &model_->skeleton.animations[clip]
          : nullptr;
  if (!data) return;
  for (size_t t = 0; t < data->tracks.size(); ++t) {
    const engine::AnimationTrack& track = data->tracks[t];
    if (track.bone >= track_.size() || track.KeyCount() == 0) continue;
    int32_t& chosen = track_[track.bone];
    // Rotation says the most about a bone's motion; otherwise the first animated channel.
    if (chosen < 0 || (track.target == engine::TrackTarget::kRotation &&
                       data->tracks[chosen].target != engine::TrackTarget::kRotation)) {
      chosen = static_cast<int32_t>(t);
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
    const engine::AnimationData& data = model_->skeleton.animations[clip];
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
  const engine::AnimationData& data = model_->skeleton.animations[clip_];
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

void TeachingView::AddText(engine::TextOverlay& text, int width, int height,
                           const engine::Camera& camera, const glm::mat4& characterWorld) {
  if (!active_ || !model_) return;
  const engine::AnimatedModelData& skeleton = model_->skeleton;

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
    text.Panel(x - 0.5f * labelWidth - 4, y - 3, labelWidth + 8, 16, glm::vec4(0, 0, 0, 0.55f));
    text.Print(x - 0.5f * labelWidth, y, labels[i], kTitle, kTextScale);
  }

  // The panel on the right: clip, time scale, then one line per bone.
  constexpr float kKeyColumn = 190.0f, kTimeColumn = 250.0f, kFractionColumn = 330.0f;
  const float panelWidth = 375.0f;
  const float x = width - panelWidth - 8.0f;
  float y = 8.0f;
  const int fixedLines = 5;
  const int room = static_cast<int>((height - 24.0f) / kLineHeight) - fixedLines;
  const int bones = static_cast<int>(skeleton.BoneCount());
  const int shown = bones < room ? bones : (room > 0 ? room : 0);
  text.Panel(x, y, panelWidth, (fixedLines + shown + (shown < bones)) * kLineHeight + 12.0f,
             glm::vec4(0.04f, 0.05f, 0.08f, 0.72f));
  y += 6.0f;
  const engine::AnimationData* clip = clip_ >= 0 ? &skeleton.animations[clip_] : nullptr;
  std::snprintf(line_, sizeof(line_), "teaching view (T)   speed x%g", TeachingView::TimeScale());
  text.Print(x + 8, y, line_, kTitle, kTextScale);
  y += kLineHeight;
  text.Print(x + 8, y, "M slower   N single step   P resume", kStill, kTextScale);
  y += kLineHeight;
  std::snprintf(line_, sizeof(line_), "clip %s   t = %.4f s of %.3f s",
                clip ? clip->name.c_str() : "(bind pose)", time_, clip ? clip->duration : 0.0f);
  text.Print(x + 8, y, line_, kText, kTextScale);
  y += kLineHeight;
  text.Print(x + 8, y, "bone", kStill, kTextScale);
  text.Print(x + kKeyColumn, y, "key", kStill, kTextScale);
  text.Print(x + kTimeColumn, y, "key time", kStill, kTextScale);
  text.Print(x + kFractionColumn, y, "u", kStill, kTextScale);
  y += kLineHeight;
  text.Print(x + 8, y, "u: 0 at the key, 1 at the next one", kStill, kTextScale);
  y += kLineHeight;
  for (int b = 0; b < shown; ++b) {
    const float indent = 8.0f * static_cast<float>(depth_[b] < 10 ? depth_[b] : 10);
    const int key = key_[b];
    const bool animated = clip && key >= 0;
    text.Print(x + 8 + indent, y, skeleton.boneNames[b].c_str(), animated ? kText : kStill,
               kTextScale);
    if (animated) {
      const engine::AnimationTrack& track = clip->tracks[track_[b]];
      const float* times = clip->Times(track);
      const float keyTime = times[key];
      float u = 0.0f;
      if (static_cast<size_t>(key) + 1 < track.KeyCount()) {
        const float span = times[key + 1] - keyTime;
        u = span > 0.0f ? (time_ - keyTime) / span : 0.0f;
        u = u < 0.0f ? 0.0f : (u > 1.0f ? 1.0f : u);
      }
      std::snprintf(line_, sizeof(line_), "%d/%zu", key, track.KeyCount());
      text.Print(x + kKeyColumn, y, line_, kText, kTextScale);
      std::snprintf(line_, sizeof(line_), "%.3f s", keyTime);
      text.Print(x + kTimeColumn, y, line_, kText, kTextScale);
      std::snprintf(line_, sizeof(line_), "%.2f", u);
      text.Print(x + kFractionColumn, y, line_, kText, kTextScale);
    } else {
      text.Print(x + kKeyColumn, y, "-", kStill, kTextScale);
    }
    y += kLineHeight;
  }
  if (shown < bones) {
    std::snprintf(line_, sizeof(line_), "... %d more bones", bones - shown);
    text.Print(x + 8, y, line_, kStill, kTextScale);
  }
}

}  // namespace walker
