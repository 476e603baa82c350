#pragma once
// Preview: a small CPU rasteriser that draws the hero from the front and the side into a PNG.
//
// It skins the mesh on the CPU (linear blend of the four palette matrices, like the runtime
// shader), shades with one directional light and the painted texture, and keeps a depth buffer.
// The image is two square panels (front, then right side), each spanning 2.5 m of height with a
// line at ground level. Meant for eyeballing the model and its poses; not part of the content.

#include <string>

#include "hero_mesh.h"
#include "hero_skeleton.h"
#include "texture_painter.h"

namespace herogen {

// Returns false with a message naming the file if the PNG cannot be written.
bool WritePreview(const HeroMesh& mesh, const RgbImage& texture, const Pose& pose,
                  const std::string& path, int panel_size, std::string* error);

}  // namespace herogen
