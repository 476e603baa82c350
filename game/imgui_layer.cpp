#include "game/imgui_layer.h"

#include <cstddef>

#include <imgui.h>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "engine/graphics/gl.h"

namespace walker {

ImGuiLayer::ImGuiLayer() : program_("imgui_panel.vert", "imgui_panel.frag") {
  projection_ = program_.Location("matProjection");
  atlas_ = program_.Location("atlas");
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini left in the working directory
  io.BackendRendererName = "walker-engine-gl";
  io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 4.0f;

  unsigned char* pixels = nullptr;
  int width = 0, height = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
  glGenTextures(1, &fontTexture_);
  glBindTexture(GL_TEXTURE_2D, fontTexture_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  io.Fonts->SetTexID(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(fontTexture_)));

  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vertexBuffer_);
  glGenBuffers(1, &indexBuffer_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(ImDrawVert),
                        reinterpret_cast<void*>(offsetof(ImDrawVert, pos)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(ImDrawVert),
                        reinterpret_cast<void*>(offsetof(ImDrawVert, uv)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(ImDrawVert),
                        reinterpret_cast<void*>(offsetof(ImDrawVert, col)));
  glBindVertexArray(0);
}

ImGuiLayer::~ImGuiLayer() {
  glDeleteBuffers(1, &indexBuffer_);
  glDeleteBuffers(1, &vertexBuffer_);
  glDeleteVertexArrays(1, &vao_);
  glDeleteTextures(1, &fontTexture_);
  ImGui::DestroyContext();
}

void ImGuiLayer::BeginFrame(int width, int height, float dt, const engine::InputState& input) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DeltaTime = dt > 0.0f ? dt : 1.0f / 60.0f;
  const glm::vec2 mouse = input.MousePosition();
  io.MousePos = ImVec2(mouse.x, mouse.y);
  for (int button = 0; button < 3; ++button) io.MouseDown[button] = input.MouseDown(button);
  io.MouseWheel = input.FrameWheel();
  ImGui::NewFrame();
}

bool ImGuiLayer::WantsMouse() const {
  return ImGui::GetIO().WantCaptureMouse;
}

void ImGuiLayer::Render() {
  ImGui::Render();
  const ImDrawData* data = ImGui::GetDrawData();
  if (!data || data->CmdListsCount == 0) return;
  const float width = data->DisplaySize.x, height = data->DisplaySize.y;
  if (width <= 0.0f || height <= 0.0f) return;

  program_.Use();
  const glm::mat4 projection = glm::ortho(data->DisplayPos.x, data->DisplayPos.x + width,
                                          data->DisplayPos.y + height, data->DisplayPos.y);
  glUniformMatrix4fv(projection_, 1, GL_FALSE, glm::value_ptr(projection));
  glUniform1i(atlas_, 0);
  glActiveTexture(GL_TEXTURE0);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_SCISSOR_TEST);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer_);
  for (int list = 0; list < data->CmdListsCount; ++list) {
    const ImDrawList* commands = data->CmdLists[list];
    glBufferData(GL_ARRAY_BUFFER, commands->VtxBuffer.Size * sizeof(ImDrawVert),
                 commands->VtxBuffer.Data, GL_STREAM_DRAW);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, commands->IdxBuffer.Size * sizeof(ImDrawIdx),
                 commands->IdxBuffer.Data, GL_STREAM_DRAW);
    for (int c = 0; c < commands->CmdBuffer.Size; ++c) {
      const ImDrawCmd& command = commands->CmdBuffer[c];
      if (command.UserCallback) continue;  // the panel uses none
      const ImVec4 clip(
          command.ClipRect.x - data->DisplayPos.x, command.ClipRect.y - data->DisplayPos.y,
          command.ClipRect.z - data->DisplayPos.x, command.ClipRect.w - data->DisplayPos.y);
      if (clip.z <= clip.x || clip.w <= clip.y) continue;
      // GL's scissor origin is the bottom-left corner.
      glScissor(static_cast<int>(clip.x), static_cast<int>(height - clip.w),
                static_cast<int>(clip.z - clip.x), static_cast<int>(clip.w - clip.y));
      glBindTexture(GL_TEXTURE_2D,
                    static_cast<unsigned>(reinterpret_cast<intptr_t>(command.GetTexID())));
      glDrawElementsBaseVertex(
          GL_TRIANGLES, static_cast<GLsizei>(command.ElemCount),
          sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT,
          reinterpret_cast<void*>(static_cast<intptr_t>(command.IdxOffset * sizeof(ImDrawIdx))),
          static_cast<GLint>(command.VtxOffset));
    }
  }
  glBindVertexArray(0);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
}

}  // namespace walker
