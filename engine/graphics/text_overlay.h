#pragma once
// TextOverlay: screen-space text and translucent panels for help screens and statistics.
//
// Glyphs come from stb_easy_font, which describes each character as a few axis-aligned segments
// (quads); they are turned into triangles and drawn in one call with alpha blending. Layout: a
// vertex array (position in pixels from the top-left corner, colour) sized once for `capacity`
// quads; text beyond it is dropped rather than allocating, so a frame never allocates.

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "engine/graphics/shader_program.h"

namespace engine {

class TextOverlay {
 public:
  explicit TextOverlay(size_t capacityQuads = 8192);
  ~TextOverlay();
  TextOverlay(const TextOverlay&) = delete;
  TextOverlay& operator=(const TextOverlay&) = delete;

  void Clear() { vertexCount_ = 0; }
  // Text at (x, y) pixels, glyphs `scale` times stb_easy_font's 7-pixel-high size. '\n' breaks
  // lines. Returns the height drawn in pixels.
  float Print(float x, float y, const char* text, const glm::vec4& color, float scale = 2.0f);
  void Panel(float x, float y, float width, float height, const glm::vec4& color);
  // Draws everything added since Clear() over the frame.
  void Draw(int screenWidth, int screenHeight);

  static float TextWidth(const char* text, float scale = 2.0f);

 private:
  struct Vertex {
    glm::vec2 position;
    glm::vec4 color;
  };
  void Quad(const glm::vec2& a, const glm::vec2& b, const glm::vec4& color);

  ShaderProgram program_;
  int screenSize_;
  unsigned vao_ = 0, buffer_ = 0;
  std::vector<Vertex> vertices_;
  std::vector<char> glyphScratch_;  // stb_easy_font's output for one string
  size_t vertexCount_ = 0;
};

}  // namespace engine
