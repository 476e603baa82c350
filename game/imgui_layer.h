#pragma once
// ImGuiLayer: Dear ImGui on the engine's own GL loader, for the in-game panel.
//
// ImGui's bundled OpenGL3 backend loads GL through libGL, which the engine never links; this
// renderer draws ImGui's lists with the engine's entry points instead (one program, one vertex
// array, the font atlas as an RGBA texture, scissor rectangles per command). Input comes from the
// engine's InputState (mouse position, buttons and wheel), so the panel sees the same events as
// the game. One layer per process (ImGui keeps a global context).

#include "engine/graphics/shader_program.h"
#include "engine/input/input_state.h"

namespace walker {

class ImGuiLayer {
 public:
  ImGuiLayer();
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  // Starts a frame of widgets; call ImGui:: functions between BeginFrame and Render.
  void BeginFrame(int width, int height, float dt, const engine::InputState& input);
  void Render();
  // True while the pointer is over the panel or one of its widgets is in use.
  bool WantsMouse() const;

 private:
  engine::ShaderProgram program_;
  int projection_, atlas_;
  unsigned vao_ = 0, vertexBuffer_ = 0, indexBuffer_ = 0, fontTexture_ = 0;
};

}  // namespace walker
