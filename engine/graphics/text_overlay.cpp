#include "engine/graphics/text_overlay.h"

#include <cstring>

#include <stb/stb_easy_font.h>

#include "engine/graphics/gl.h"

namespace engine {
namespace {

// stb_easy_font writes 4 vertices per quad, each x, y, z floats and 4 colour bytes.
struct EasyFontVertex {
  float x, y, z;
  unsigned char rgba[4];
};

}  // namespace

TextOverlay::TextOverlay(size_t capacityQuads)
    : program_("overlay_text.vert", "overlay_text.frag"),
      vertices_(capacityQuads * 6),
      glyphScratch_(capacityQuads * 4 * sizeof(EasyFontVertex)) {
  screenSize_ = program_.Location("screenSize");
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &buffer_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices_.size() * sizeof(Vertex)), nullptr,
               GL_DYNAMIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<void*>(offsetof(Vertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<void*>(offsetof(Vertex, color)));
  glBindVertexArray(0);
}

TextOverlay::~TextOverlay() {
  glDeleteBuffers(1, &buffer_);
  glDeleteVertexArrays(1, &vao_);
}

void TextOverlay::Quad(const glm::vec2& a, const glm::vec2& b, const glm::vec4& color) {
  if (vertexCount_ + 6 > vertices_.size()) return;
  Vertex* v = &vertices_[vertexCount_];
  v[0] = {{a.x, a.y}, color};
  v[1] = {{a.x, b.y}, color};
  v[2] = {{b.x, b.y}, color};
  v[3] = {{a.x, a.y}, color};
  v[4] = {{b.x, b.y}, color};
  v[5] = {{b.x, a.y}, color};
  vertexCount_ += 6;
}

void TextOverlay::Panel(float x, float y, float width, float height, const glm::vec4& color) {
  Quad({x, y}, {x + width, y + height}, color);
}

float TextOverlay::Print(float x, float y, const char* text, const glm::vec4& color, float scale) {
  // stb_easy_font takes a mutable pointer but only reads the text.
  char* mutableText = const_cast<char*>(text);
  const int quads = stb_easy_font_print(0.0f, 0.0f, mutableText, nullptr, glyphScratch_.data(),
                                        static_cast<int>(glyphScratch_.size()));
  const auto* glyph = reinterpret_cast<const EasyFontVertex*>(glyphScratch_.data());
  for (int q = 0; q < quads; ++q) {
    const EasyFontVertex& a = glyph[q * 4];
    const EasyFontVertex& c = glyph[q * 4 + 2];
    Quad({x + a.x * scale, y + a.y * scale}, {x + c.x * scale, y + c.y * scale}, color);
  }
  return static_cast<float>(stb_easy_font_height(mutableText)) * scale;
}

float TextOverlay::TextWidth(const char* text, float scale) {
  return static_cast<float>(stb_easy_font_width(const_cast<char*>(text))) * scale;
}

void TextOverlay::Draw(int screenWidth, int screenHeight) {
  if (vertexCount_ == 0) return;
  program_.Use();
  glUniform2fv(screenSize_, 1, &glm::vec2(screenWidth, screenHeight)[0]);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(vertexCount_ * sizeof(Vertex)),
                  vertices_.data());
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertexCount_));
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glBindVertexArray(0);
}

}  // namespace engine
