#include "game/debug_overlay.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdio>

#include "engine/graphics/heatmap_palette.h"
#include "game/key_help.h"
#include "game/locomotion.h"
#ifdef WALKER_HAS_IMGUI
#include <imgui.h>
#endif

namespace walker {

DebugOverlay::DebugOverlay() = default;
DebugOverlay::~DebugOverlay() = default;

void DebugOverlay::Load(CharacterRig& rig, const CharacterController& hero, TeachingView& teaching,
                        const Collectibles& gems, bool windowed) {
  rig_ = &rig;
  hero_ = &hero;
  teaching_ = &teaching;
  gems_ = &gems;
  lines_ = std::make_unique<engine::DebugDraw>(4 * rig.Skeleton().BoneCount() + 96);
  text_ = std::make_unique<engine::TextOverlay>();
#ifdef WALKER_HAS_IMGUI
  if (windowed) panel_ = std::make_unique<ImGuiLayer>();
#else
  (void)windowed;
#endif
}

void DebugOverlay::Unload() {
  text_.reset();
#ifdef WALKER_HAS_IMGUI
  panel_.reset();
#endif
  lines_.reset();
}

bool DebugOverlay::PanelWantsMouse() const {
#ifdef WALKER_HAS_IMGUI
  return panel_ && panel_->WantsMouse();
#else
  return false;
#endif
}

void DebugOverlay::Draw(engine::GraphicsDevice& device, const engine::Camera& camera,
                        const glm::mat4& heroWorld, const FrameTimings& timings,
                        const engine::InputState& input, ViewChoices* choices) {
  const DebugView view = choices->view;
  if (view == DebugView::kSkeleton || view == DebugView::kWeights) {
    DrawSkeleton(camera, heroWorld, *choices);
  }
  if (view == DebugView::kFootIk) DrawFootIk(camera);
  // Headless frames (tests, screenshots) must be reproducible, so the panel with its timings is
  // left out there; the help overlay still shows when a script presses F1.
  if (!device.IsHeadless() || choices->showHelp) DrawStatusAndHelp(device, timings, *choices);
  if (!rig_->Posing()) DrawGemCounter(device);
  if (view == DebugView::kWeights) DrawHeatmapKey(device);
  if (teaching_->Active() && !choices->showHelp) {
    // No timings in this panel, so it is drawn headless too and screenshots stay reproducible.
    // Both it and the help want the top right; the help wins until F1 closes it.
    text_->Clear();
    teaching_->AddText(*text_, device.Width(), device.Height(), camera, heroWorld);
    text_->Draw(device.Width(), device.Height());
  }
#ifdef WALKER_HAS_IMGUI
  if (panel_) {
    panel_->BeginFrame(device.Width(), device.Height(),
                       static_cast<float>(timings.frameMs / 1000.0), input);
    BuildPanel(timings, choices);
    panel_->Render();
  }
#else
  (void)input;
#endif
}

void DebugOverlay::DrawSkeleton(const engine::Camera& camera, const glm::mat4& heroWorld,
                                const ViewChoices& choices) {
  const engine::AnimatedModel& model = rig_->Animation();
  const engine::AnimatedModelData& skeleton = rig_->Skeleton();
  lines_->Skeleton(model.BonesAbsolute().data(), skeleton.BonesParent().data(),
                   skeleton.BoneCount(), heroWorld, glm::vec4(1.0f, 0.9f, 0.2f, 1.0f),
                   glm::vec4(0.2f, 0.9f, 1.0f, 1.0f));
  if (choices.view == DebugView::kWeights &&
      choices.debugBone < static_cast<int>(skeleton.BoneCount())) {
    lines_->Point(glm::vec3(heroWorld * model.BoneAbsolute(choices.debugBone)[3]),
                  glm::vec4(1.0f, 0.2f, 0.2f, 1.0f));
  }
  lines_->Flush(camera.Projection() * camera.View(), 9.0f, 4.0f);
}

void DebugOverlay::DrawFootIk(const engine::Camera& camera) {
  // The ground rays, the ankle targets and the knee planes.
  const engine::FootIk& footIk = rig_->FootPlacement();
  if (!footIk.Bound()) return;
  const glm::vec4 ray(1.0f, 0.85f, 0.2f, 1.0f), miss(0.6f, 0.6f, 0.6f, 1.0f);
  const glm::vec4 target(1.0f, 0.25f, 0.2f, 1.0f), plane(0.2f, 0.9f, 1.0f, 1.0f);
  const glm::vec4 sole(0.3f, 1.0f, 0.4f, 1.0f);
  for (int leg = 0; leg < 2; ++leg) {
    const engine::FootState& foot = footIk.Foot(leg);
    // The knee plane: hip, knee and ankle as a triangle; the ray over it, beside the shin.
    lines_->Line(foot.hip, foot.knee, plane);
    lines_->Line(foot.knee, foot.ankle, plane);
    lines_->Line(foot.ankle, foot.hip, plane);
    lines_->Line(foot.rayStart, foot.rayEnd, foot.hit ? ray : miss);
    if (foot.hit) lines_->Line(foot.rayEnd, foot.rayEnd + 0.15f * foot.normal, ray);
    const float size = 0.04f;
    for (int axis = 0; axis < 3; ++axis) {
      glm::vec3 offset(0.0f);
      offset[axis] = size;
      lines_->Line(foot.target - offset, foot.target + offset, target);
    }
    lines_->Point(foot.target, target);
    lines_->Point(foot.sole, sole);
  }
  lines_->Flush(camera.Projection() * camera.View(), 9.0f, 3.0f);
}

namespace {

// The gem counter's text scale and vertical extent: half size on small frames, so the line never
// covers the top of the view; 7 glyph units of padding round one 7-unit line.
struct GemBox {
  float scale, top, bottom;
};
GemBox GemCounterBox(const engine::GraphicsDevice& device) {
  const float scale = device.Height() < 400 ? 1.0f : 2.0f;
  return {scale, 4.0f * scale, 4.0f * scale + 21.0f * scale};
}

}  // namespace

void DebugOverlay::DrawStatusAndHelp(const engine::GraphicsDevice& device,
                                     const FrameTimings& timings, const ViewChoices& choices) {
  text_->Clear();
  const glm::vec4 dim(0.85f, 0.9f, 1.0f, 0.9f);

  // Status panel, top left, when there is no ImGui panel to show the same and more. It carries
  // timings, so headless frames (reproducible screenshots) leave it out even with the help open.
  bool textStatus = !device.IsHeadless();
#ifdef WALKER_HAS_IMGUI
  textStatus = textStatus && !panel_;
#endif
  if (textStatus) DrawStatusText(timings, choices);

  if (choices.showHelp) {
    if (helpFrameWidth_ != device.Width() || helpFrameHeight_ != device.Height()) {
      help_ = FitHelpPanel(device.Width(), device.Height(), GemCounterBox(device).bottom + 8.0f);
      helpFrameWidth_ = device.Width();
      helpFrameHeight_ = device.Height();
    }
    size_t lineCount = 0;
    const HelpLine* help = HelpLines(&lineCount);
    text_->Panel(help_.x, help_.y, help_.width, help_.height,
                 glm::vec4(0.04f, 0.05f, 0.08f, 0.78f));
    const float left = help_.x + help_.pad;
    text_->Print(left, help_.titleY, kHelpTitle, glm::vec4(1.0f, 0.85f, 0.5f, 1.0f), help_.scale);
    for (size_t i = 0; i < lineCount; ++i) {
      const float lineY = help_.firstLineY + float(i) * help_.line;
      text_->Print(left, lineY, help[i].keys, glm::vec4(0.6f, 0.85f, 1.0f, 1.0f), help_.scale);
      text_->Print(left + help_.keyColumn, lineY, help[i].action, dim, help_.scale);
    }
  } else {
    text_->Print(18, device.Height() - 30.0f, "F1 help", dim);
  }
  text_->Draw(device.Width(), device.Height());
}

void DebugOverlay::DrawStatusText(const FrameTimings& timings, const ViewChoices& choices) {
  const engine::AnimatedModelData& skeleton = rig_->Skeleton();
  const int browsedClip = rig_->BrowsedClip();
  const bool heatmap = choices.view == DebugView::kWeights;
  ClipWeight active[3];
  const int activeCount = ActiveClips(rig_->Animation(), active);
  int written =
      std::snprintf(textBuffer_, sizeof(textBuffer_),
                    "%s   %s   %.2f m/s   view: %s%s\n"
                    "frame %.2f ms   update %.3f ms\n",
                    rig_->Name(), rig_->ModeName(), hero_->Speed(), Info(choices.view).label,
                    choices.paused ? "   PAUSED" : "", timings.frameMs, timings.updateMs);
  // Each line only while the buffer has room: snprintf reports what it would have written.
  const auto room = [&] { return written > 0 && written < static_cast<int>(sizeof(textBuffer_)); };
  for (int i = 0; i < activeCount && room(); ++i) {
    written += std::snprintf(textBuffer_ + written, sizeof(textBuffer_) - written,
                             "clip %-16s weight %.2f\n",
                             skeleton.Animations()[active[i].clip].name.c_str(), active[i].weight);
  }
  if (browsedClip >= 0 && room()) {
    written += std::snprintf(textBuffer_ + written, sizeof(textBuffer_) - written,
                             "browsing clip %d/%d at x%.3g (C next, -/= speed)\n", browsedClip + 1,
                             rig_->Animation().ClipCount(), rig_->BrowseSpeed());
  }
  if (heatmap && room() && choices.debugBone < static_cast<int>(skeleton.BoneCount())) {
    std::snprintf(textBuffer_ + written, sizeof(textBuffer_) - written,
                  "heatmap bone %d: %s (Q/E to change)\n", choices.debugBone,
                  skeleton.BoneNames()[choices.debugBone].c_str());
  }
  text_->Panel(8, 8, 560, 16 + 24.0f * (2 + activeCount + heatmap + (browsedClip >= 0)),
               glm::vec4(0.05f, 0.07f, 0.1f, 0.55f));
  text_->Print(18, 16, textBuffer_, glm::vec4(1.0f));
}

void DebugOverlay::DrawGemCounter(const engine::GraphicsDevice& device) {
  const Collectibles& gems = *gems_;
  if (gems.Count() == 0) return;
  if (gems.Finished()) {
    std::snprintf(gemText_, sizeof(gemText_), "all %d gems in %.1f s - R plays again", gems.Count(),
                  gems.Elapsed());
  } else {
    std::snprintf(gemText_, sizeof(gemText_), "gems %d/%d   %.1f s", gems.Collected(), gems.Count(),
                  gems.Elapsed());
  }
  const GemBox box = GemCounterBox(device);
  const float scale = box.scale, pad = 7.0f * scale;
  const float width = engine::TextOverlay::TextWidth(gemText_, scale) + 2 * pad;
  const float x = 0.5f * (device.Width() - width), y = box.top;
  text_->Clear();
  text_->Panel(x, y, width, box.bottom - box.top, glm::vec4(0.05f, 0.07f, 0.1f, 0.6f));
  text_->Print(x + pad, y + pad, gemText_, glm::vec4(1.0f, 0.85f, 0.35f, 1.0f), scale);
  text_->Draw(device.Width(), device.Height());
}

void DebugOverlay::DrawHeatmapKey(const engine::GraphicsDevice& device) {
  // Bottom right, clear of the other panels; no timings, so headless frames show it too.
  const float barHeight = std::min(200.0f, 0.35f * device.Height());
  text_->Clear();
  engine::AddHeatmapKey(*text_, device.Width() - 30.0f, device.Height() - barHeight - 16.0f, 16.0f,
                        barHeight);
  text_->Draw(device.Width(), device.Height());
}

void DebugOverlay::UpdateTitle(engine::GraphicsDevice& device, const FrameTimings& timings,
                               bool paused) {
  GLFWwindow* window = device.Window();
  if (!window) return;
  // A few times a second is plenty, and keeps the title readable.
  if (++framesSinceTitle_ < 15) return;
  framesSinceTitle_ = 0;
  std::snprintf(titleBuffer_, sizeof(titleBuffer_), "walker - %s - frame %.2f ms, update %.3f ms%s",
                rig_->Name(), timings.frameMs, timings.updateMs, paused ? " - paused" : "");
  glfwSetWindowTitle(window, titleBuffer_);
}

#ifdef WALKER_HAS_IMGUI
void DebugOverlay::BuildPanel(const FrameTimings& timings, ViewChoices* choices) {
  const engine::AnimatedModelData& skeleton = rig_->Skeleton();
  ImGui::SetNextWindowPos(ImVec2(10.0f, 10.0f), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(390.0f, 0.0f), ImGuiCond_FirstUseEver);
  ImGui::Begin("walker");
  ImGui::Text("%s: %zu bones, %zu clips", rig_->Name(), skeleton.BoneCount(),
              skeleton.Animations().size());
  ImGui::Text("frame %.2f ms   update %.3f ms", timings.frameMs, timings.updateMs);
  ImGui::Text("%s   %.2f m/s   heading %.0f deg", rig_->ModeName(), hero_->Speed(),
              glm::degrees(hero_->Heading()));
  ImGui::Checkbox("pause (P)", &choices->paused);
  if (ImGui::CollapsingHeader("Clips", ImGuiTreeNodeFlags_DefaultOpen)) BuildPanelClips();
  if (ImGui::CollapsingHeader("Debug views", ImGuiTreeNodeFlags_DefaultOpen)) {
    BuildPanelViews(choices);
  }
  ImGui::End();
}

void DebugOverlay::BuildPanelClips() {
  const engine::AnimatedModelData& skeleton = rig_->Skeleton();
  const engine::AnimatedModel& animation = rig_->Animation();
  ImGui::TextDisabled("click a clip to play it in place (C)");
  for (int i = 0; i < static_cast<int>(skeleton.Animations().size()); ++i) {
    ImGui::PushID(i);
    const bool browsed = rig_->BrowsedClip() == i;
    if (ImGui::Selectable(skeleton.Animations()[i].name.c_str(), browsed, 0,
                          ImVec2(200.0f, 0.0f))) {
      rig_->Browse(browsed ? -1 : i);
    }
    ImGui::SameLine(220.0f);
    ImGui::Text("%.2f s", skeleton.Animations()[i].duration);
    ImGui::PopID();
  }
  if (ImGui::Button("back to play")) rig_->Browse(-1);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(170.0f);
  float speed = rig_->BrowseSpeed();
  if (ImGui::SliderFloat("speed", &speed, 0.125f, 4.0f, "%.2fx")) rig_->SetBrowseSpeed(speed);
  ImGui::Separator();
  ClipWeight active[3];
  const int count = ActiveClips(animation, active);
  for (int i = 0; i < count; ++i) {
    ImGui::ProgressBar(active[i].weight, ImVec2(200.0f, 0.0f),
                       skeleton.Animations()[active[i].clip].name.c_str());
    ImGui::SameLine();
    ImGui::Text(i == 0 ? "current"
                       : (animation.LayerClip() == active[i].clip ? "layer" : "fading out"));
  }
}

void DebugOverlay::BuildPanelViews(ViewChoices* choices) {
  const engine::AnimatedModelData& skeleton = rig_->Skeleton();
  int view = static_cast<int>(choices->view);
  for (int i = 0; i < kDebugViewCount; ++i) {
    if (i % 3 != 0) ImGui::SameLine();
    char label[48];
    std::snprintf(label, sizeof(label), "%s%s%s", kDebugViews[i].key,
                  *kDebugViews[i].key ? " " : "", kDebugViews[i].label);
    ImGui::RadioButton(label, &view, i);
  }
  choices->view = static_cast<DebugView>(view);
  const char* current = choices->debugBone < static_cast<int>(skeleton.BoneCount())
                            ? skeleton.BoneNames()[choices->debugBone].c_str()
                            : "";
  if (ImGui::BeginCombo("heatmap bone", current)) {
    for (int i = 0; i < static_cast<int>(skeleton.BoneCount()); ++i) {
      if (ImGui::Selectable(skeleton.BoneNames()[i].c_str(), choices->debugBone == i)) {
        choices->debugBone = i;
        choices->view = DebugView::kWeights;
      }
    }
    ImGui::EndCombo();
  }
}
#else
void DebugOverlay::BuildPanel(const FrameTimings&, ViewChoices*) {}
void DebugOverlay::BuildPanelClips() {}
void DebugOverlay::BuildPanelViews(ViewChoices*) {}
#endif

}  // namespace walker
