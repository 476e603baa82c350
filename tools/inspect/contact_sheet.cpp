#include "tools/inspect/contact_sheet.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include "engine/graphics/gl.h"
#include "engine/graphics/heatmap_palette.h"
#include "engine/graphics/mesh_lod.h"
#include "engine/graphics/text_overlay.h"
#include "tools/inspect/lod_views.h"

namespace inspect {
namespace {

constexpr int kMaxCellSide = 4096;
constexpr int kMaxSheetSide = 16384;
constexpr float kLabelScale = 2.0f;

}  // namespace

std::vector<SheetFrame> EvenFrames(const engine::AnimationData& clip, int count) {
  std::vector<SheetFrame> frames;
  for (int i = 0; i < count; ++i) {
    frames.push_back(
        {clip.name, clip.duration * static_cast<float>(i) / static_cast<float>(count)});
  }
  return frames;
}

std::string FrameLabel(const SheetFrame& frame, size_t triangles) {
  char text[48];
  if (frame.lod >= 0) {
    std::snprintf(text, sizeof(text), "L%d %zu tris", frame.lod, triangles);
    return text;
  }
  if (frame.clip.empty()) return "bind pose";
  char time[32];
  std::snprintf(time, sizeof(time), "  %.3f s", frame.time);
  return frame.clip + time;
}

engine::Image RenderContactSheet(engine::GraphicsDevice& device,
                                 const ContactSheetRequest& request) {
  if (!request.model) throw std::runtime_error("contact sheet: no model");
  if (request.frames.empty()) throw std::runtime_error("contact sheet: no frames to render");
  if (request.cellWidth < 16 || request.cellHeight < 16 || request.cellWidth > kMaxCellSide ||
      request.cellHeight > kMaxCellSide) {
    throw std::runtime_error("contact sheet: cell size must be between 16 and 4096 pixels");
  }
  const int count = static_cast<int>(request.frames.size());
  const int columns = request.columns > 0 ? std::min(request.columns, count) : count;
  const int rows = (count + columns - 1) / columns;
  if (static_cast<long>(columns) * request.cellWidth > kMaxSheetSide ||
      static_cast<long>(rows) * request.cellHeight > kMaxSheetSide) {
    throw std::runtime_error("contact sheet: the sheet would be larger than 16384 pixels a side");
  }
  if (device.IsHeadless()) device.ResizeOffscreen(request.cellWidth, request.cellHeight);
  if (device.Width() != request.cellWidth || device.Height() != request.cellHeight) {
    throw std::runtime_error("contact sheet: the device does not match the cell size");
  }

  // One renderer per kind of cell: the model as authored, or at a level of detail, and either
  // textured or as regions. Every kind has the same vertices, so one framing fits all.
  struct CellKind {
    std::unique_ptr<PosedModelRenderer> renderer;
    size_t triangles = 0;
  };
  std::vector<CellKind> kinds(2 * (engine::kLodLevels + 1));
  auto kindOf = [&](const SheetFrame& frame) -> CellKind& {
    if (frame.lod >= engine::kLodLevels) {
      throw std::runtime_error("contact sheet: no level of detail " + std::to_string(frame.lod) +
                               " (levels 0 to " + std::to_string(engine::kLodLevels - 1) + ")");
    }
    const int lod = frame.lod < 0 ? -1 : frame.lod;
    CellKind& kind = kinds[2 * (lod + 1) + (frame.regions ? 1 : 0)];
    if (!kind.renderer) {
      std::shared_ptr<const engine::ModelData> model = request.model;
      if (lod >= 0) model = std::make_shared<const engine::ModelData>(ModelAtLod(*model, lod));
      kind.triangles = model->indices.size() / 3;
      if (frame.regions) model = std::make_shared<const engine::ModelData>(RegionModel(*model));
      kind.renderer = std::make_unique<PosedModelRenderer>(std::move(model));
    }
    return kind;
  };
  PosedModelRenderer& first = *kindOf(request.frames[0]).renderer;
  engine::Bounds framing = first.Pose(request.frames[0].clip, request.frames[0].time);
  for (const SheetFrame& frame : request.frames)
    framing = engine::Union(framing, first.Pose(frame.clip, frame.time));

  engine::Image sheet;
  sheet.width = columns * request.cellWidth;
  sheet.height = rows * request.cellHeight;
  sheet.rgba.resize(static_cast<size_t>(sheet.width) * sheet.height * 4);
  const glm::vec4& bg = request.picture.background;
  for (size_t p = 0; p < sheet.rgba.size(); p += 4) {
    sheet.rgba[p + 0] = static_cast<uint8_t>(bg.r * 255.0f + 0.5f);
    sheet.rgba[p + 1] = static_cast<uint8_t>(bg.g * 255.0f + 0.5f);
    sheet.rgba[p + 2] = static_cast<uint8_t>(bg.b * 255.0f + 0.5f);
    sheet.rgba[p + 3] = 255;
  }

  engine::TextOverlay text(1024);
  for (int i = 0; i < count; ++i) {
    const SheetFrame& frame = request.frames[i];
    CellKind& kind = kindOf(frame);
    kind.renderer->Pose(frame.clip, frame.time);
    device.BeginFrame();
    PosePictureOptions picture = request.picture;
    picture.wireframe = picture.wireframe || frame.regions;
    kind.renderer->Draw(request.cellWidth, request.cellHeight, framing, picture);
    text.Clear();
    if (request.picture.heatmapBone >= 0) {
      // The colour key, in the cell's right margin.
      const float barHeight = 0.4f * static_cast<float>(request.cellHeight);
      engine::AddHeatmapKey(text, static_cast<float>(request.cellWidth) - 22.0f,
                            static_cast<float>(request.cellHeight) - barHeight - 14.0f, 14.0f,
                            barHeight);
    }
    if (request.labels) {
      const std::string label = FrameLabel(frame, kind.triangles);
      text.Panel(0.0f, 0.0f, static_cast<float>(request.cellWidth), 7.0f * kLabelScale + 8.0f,
                 glm::vec4(0.0f, 0.0f, 0.0f, 0.6f));
      text.Print(5.0f, 5.0f, label.c_str(), glm::vec4(1.0f, 1.0f, 1.0f, 1.0f), kLabelScale);
    }
    text.Draw(request.cellWidth, request.cellHeight);
    const engine::Image cell = device.ReadPixels();
    const int x0 = (i % columns) * request.cellWidth;
    const int y0 = (i / columns) * request.cellHeight;
    const size_t rowBytes = static_cast<size_t>(request.cellWidth) * 4;
    for (int y = 0; y < request.cellHeight; ++y) {
      std::memcpy(&sheet.rgba[(static_cast<size_t>(y0 + y) * sheet.width + x0) * 4],
                  &cell.rgba[static_cast<size_t>(y) * rowBytes], rowBytes);
    }
  }
  const std::string errors = engine::GlErrorString();
  if (!errors.empty()) throw std::runtime_error("contact sheet: GL errors: " + errors);
  return sheet;
}

}  // namespace inspect
