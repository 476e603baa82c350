#pragma once
// DebugOverlay: what is drawn over the scene, the debug and teaching views and the game's text.
//
// Over the 3D frame it draws, as the chosen debug view asks: the skeleton (with the heatmap's bone
// marked), the foot IK's rays, targets and knee planes, and the heatmap's colour key; then the
// status panel (windowed runs without the ImGui panel), the F1 help or its hint, the gem counter,
// the teaching view's key panel, and the ImGui panel, whose clip list and view buttons change the
// same choices the keys do. It also keeps the window title. Headless frames leave out everything
// that carries timings, so screenshots stay reproducible. Layout: one line batch sized at Load()
// for the skeleton and the foot IK, one text overlay, fixed char buffers for the status, the gems
// and the title, and pointers to the parts it reads, bound at Load(); no allocation per frame.
#include <memory>

#include <glm/glm.hpp>

#include "engine/graphics/camera.h"
#include "engine/graphics/debug_draw.h"
#include "engine/graphics/graphics_device.h"
#include "engine/graphics/text_overlay.h"
#include "engine/input/input_state.h"
#include "game/character_controller.h"
#include "game/character_rig.h"
#include "game/collectibles.h"
#include "game/debug_view.h"
#include "game/key_help.h"
#include "game/teaching_view.h"
#ifdef WALKER_HAS_IMGUI
#include "game/imgui_layer.h"
#endif

namespace walker {

// The player's choices of what to see, changed by the keys and by the panel.
struct ViewChoices {
  DebugView view = DebugView::kNone;
  int debugBone = 0;  // the weight heatmap's bone
  bool showHelp = false;
  bool paused = false;
};

// The loop's last timings, shown by the status panel, the ImGui panel and the title.
struct FrameTimings {
  double frameMs = 0.0;
  double updateMs = 0.0;
};

class DebugOverlay {
 public:
  DebugOverlay();
  ~DebugOverlay();

  // Binds the parts it shows, which must outlive its draws; the ImGui panel only on a window.
  void Load(CharacterRig& rig, const CharacterController& hero, TeachingView& teaching,
            const Collectibles& gems, bool windowed);
  void Unload();

  // Whether the ImGui panel has the mouse, which the camera and the input record then leave alone.
  bool PanelWantsMouse() const;
  // Everything over the scene seen through `camera`, with the hero at `heroWorld`.
  void Draw(engine::GraphicsDevice& device, const engine::Camera& camera,
            const glm::mat4& heroWorld, const FrameTimings& timings,
            const engine::InputState& input, ViewChoices* choices);
  // A few times a second, the window's title (none headless).
  void UpdateTitle(engine::GraphicsDevice& device, const FrameTimings& timings, bool paused);

 private:
  void DrawSkeleton(const engine::Camera& camera, const glm::mat4& heroWorld,
                    const ViewChoices& choices);
  void DrawFootIk(const engine::Camera& camera);  // view 5
  void DrawStatusAndHelp(const engine::GraphicsDevice& device, const FrameTimings& timings,
                         const ViewChoices& choices);
  void DrawStatusText(const FrameTimings& timings, const ViewChoices& choices);
  void DrawGemCounter(const engine::GraphicsDevice& device);  // top centre
  void DrawHeatmapKey(const engine::GraphicsDevice& device);  // bottom right
  void BuildPanel(const FrameTimings& timings, ViewChoices* choices);
  void BuildPanelClips();
  void BuildPanelViews(ViewChoices* choices);

  CharacterRig* rig_ = nullptr;
  const CharacterController* hero_ = nullptr;
  TeachingView* teaching_ = nullptr;  // its text fills its own line buffer
  const Collectibles* gems_ = nullptr;
  std::unique_ptr<engine::DebugDraw> lines_;
  std::unique_ptr<engine::TextOverlay> text_;
#ifdef WALKER_HAS_IMGUI
  std::unique_ptr<ImGuiLayer> panel_;  // windowed runs only: headless frames stay reproducible
#endif
  int framesSinceTitle_ = 0;
  char titleBuffer_[256] = {};
  char textBuffer_[1024] = {};
  char gemText_[96] = {};
  // The F1 panel's layout for the frame size it was measured at (FitHelpPanel), measured again
  // only when the size changes.
  HelpPanel help_;
  int helpFrameWidth_ = 0, helpFrameHeight_ = 0;
};

}  // namespace walker
