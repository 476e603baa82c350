#pragma once
// Contact sheet: several poses of one model rendered headless side by side into one image, each
// cell labelled with its clip and time, or a model's levels of detail side by side, each cell
// labelled with its level. Used for the guide's pictures, bug reports and reviewing content.
//
// Layout: cells of cellWidth x cellHeight pixels, `columns` per row (0: all frames in one row),
// filled left to right and top to bottom; unused cells stay the background colour. All frames
// share one framing (the union of their skinned bounds), so motion reads as motion and not as
// the camera moving. A label strip sits at the top of each cell.
#include <memory>
#include <string>
#include <vector>

#include "engine/content/animation_data.h"
#include "engine/content/model_data.h"
#include "engine/graphics/graphics_device.h"
#include "tools/inspect/posed_model_renderer.h"

namespace inspect {

struct SheetFrame {
  std::string clip;  // empty: the bind pose
  float time = 0.0f;
  // >= 0: the mesh at this level of detail (lod_views.h), labelled with the level and its
  // triangles instead of the clip and time.
  int lod = -1;
  // The dominant-bone regions of the drawn triangles in flat colours, their edges on top.
  bool regions = false;
};

struct ContactSheetRequest {
  std::shared_ptr<const engine::ModelData> model;
  std::vector<SheetFrame> frames;
  int cellWidth = 256;
  int cellHeight = 256;
  int columns = 0;
  bool labels = true;
  PosePictureOptions picture;
};

// `count` frames spread evenly over one loop of `clip`: times duration * i / count.
std::vector<SheetFrame> EvenFrames(const engine::AnimationData& clip, int count);

// "walk  0.250 s", or "bind pose"; for a level of detail, "L1 1800 tris" (`triangles` drawn).
std::string FrameLabel(const SheetFrame& frame, size_t triangles = 0);

// Renders through `device` (resized to one cell when headless). Throws std::runtime_error naming
// the problem: no frames, a cell size out of range, an unknown clip.
engine::Image RenderContactSheet(engine::GraphicsDevice& device,
                                 const ContactSheetRequest& request);

}  // namespace inspect
