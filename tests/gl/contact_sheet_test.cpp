// Contact sheets of the project's hero: the sheet's size follows the cells, every cell holds a
// drawn character, the label strip carries text, frames at different times differ, and the
// teaching variants (skeleton, heatmap) and the levels of detail change the picture.

#include <gtest/gtest.h>

#include <cstdlib>

#include "engine/content/content_manager.h"
#include "engine/graphics/mesh_lod.h"
#include "tools/inspect/contact_sheet.h"

namespace {

constexpr int kCell = 128;

struct Fixture {
  std::unique_ptr<engine::GraphicsDevice> device;
  std::shared_ptr<const engine::ModelData> hero;
};

Fixture Open() {
  engine::DeviceSettings settings;
  settings.headless = true;
  settings.width = kCell;
  settings.height = kCell;
  Fixture f;
  f.device = engine::GraphicsDevice::Create(settings);
  engine::ContentManager content(WALKER_CONTENT_DIR);
  f.hero = content.Load<engine::ModelData>("hero");
  return f;
}

// Pixels of a rectangle that differ from the sheet's background colour by more than a little.
int ForegroundPixels(const engine::Image& image, int x0, int y0, int w, int h) {
  const uint8_t* bg = image.Pixel(image.width - 1, image.height - 1);
  int count = 0;
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) {
      const uint8_t* p = image.Pixel(x, y);
      if (std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) > 24) ++count;
    }
  return count;
}

int BrightPixels(const engine::Image& image, int x0, int y0, int w, int h) {
  int count = 0;
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) {
      const uint8_t* p = image.Pixel(x, y);
      if (p[0] > 200 && p[1] > 200 && p[2] > 200) ++count;
    }
  return count;
}

int CellDifference(const engine::Image& image, int a, int b, int columns) {
  int differing = 0;
  for (int y = 0; y < kCell; ++y)
    for (int x = 0; x < kCell; ++x) {
      const uint8_t* p = image.Pixel((a % columns) * kCell + x, (a / columns) * kCell + y);
      const uint8_t* q = image.Pixel((b % columns) * kCell + x, (b / columns) * kCell + y);
      if (std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 24) ++differing;
    }
  return differing;
}

// One unlabelled cell of the hero's bind pose, the set-up the picture tests change one thing of.
inspect::ContactSheetRequest BindPoseCell(const Fixture& f) {
  inspect::ContactSheetRequest request;
  request.model = f.hero;
  request.cellWidth = request.cellHeight = kCell;
  request.labels = false;
  request.frames = {inspect::SheetFrame{}};
  return request;
}

inspect::ContactSheetRequest WalkSheet(const Fixture& f, int frames, int columns) {
  inspect::ContactSheetRequest request;
  request.model = f.hero;
  request.cellWidth = request.cellHeight = kCell;
  request.columns = columns;
  const int walk = [&] {
    for (size_t c = 0; c < f.hero->skeleton.Animations().size(); ++c)
      if (f.hero->skeleton.Animations()[c].name == "walk") return static_cast<int>(c);
    return -1;
  }();
  EXPECT_GE(walk, 0) << "the hero has no 'walk' clip";
  if (walk >= 0) request.frames = inspect::EvenFrames(f.hero->skeleton.Animations()[walk], frames);
  return request;
}

TEST(ContactSheet, GridSizeCellsDrawnAndLabelled) {
  Fixture f = Open();
  inspect::ContactSheetRequest request = WalkSheet(f, 5, 3);
  const engine::Image sheet = inspect::RenderContactSheet(*f.device, request);
  ASSERT_EQ(sheet.width, 3 * kCell);
  ASSERT_EQ(sheet.height, 2 * kCell);
  const int labelHeight = 22;
  for (int i = 0; i < 5; ++i) {
    const int x0 = (i % 3) * kCell, y0 = (i / 3) * kCell;
    EXPECT_GT(ForegroundPixels(sheet, x0, y0 + labelHeight, kCell, kCell - labelHeight), 300)
        << "cell " << i << " shows no character";
    EXPECT_GT(BrightPixels(sheet, x0, y0, kCell, labelHeight), 20)
        << "cell " << i << " has no label";
  }
  // The sixth cell is unused and stays empty.
  EXPECT_EQ(ForegroundPixels(sheet, 2 * kCell, kCell, kCell, kCell), 0);
  // A walk cycle moves: the first and a middle frame are different pictures.
  EXPECT_GT(CellDifference(sheet, 0, 2, 3), 100);

  request.labels = false;
  const engine::Image bare = inspect::RenderContactSheet(*f.device, request);
  EXPECT_LT(BrightPixels(bare, 0, 0, kCell, labelHeight),
            BrightPixels(sheet, 0, 0, kCell, labelHeight));
}

TEST(ContactSheet, SkeletonAndHeatmapChangeThePicture) {
  Fixture f = Open();
  inspect::ContactSheetRequest request = BindPoseCell(f);
  const engine::Image plain = inspect::RenderContactSheet(*f.device, request);
  request.picture.skeleton = true;
  const engine::Image skeleton = inspect::RenderContactSheet(*f.device, request);
  request.picture.skeleton = false;
  request.picture.heatmapBone = 1;
  const engine::Image heatmap = inspect::RenderContactSheet(*f.device, request);
  auto differing = [](const engine::Image& a, const engine::Image& b) {
    int n = 0;
    for (size_t i = 0; i < a.rgba.size(); i += 4)
      if (std::abs(a.rgba[i] - b.rgba[i]) + std::abs(a.rgba[i + 1] - b.rgba[i + 1]) > 30) ++n;
    return n;
  };
  EXPECT_GT(differing(plain, skeleton), 50);
  EXPECT_GT(differing(plain, heatmap), 300);
}

// Levels of detail: every cell holds a character, level 2 (a few hundred triangles) is a
// different picture from level 0, the regions' flat colours and edges differ from the textured
// mesh, and each label names the level and the triangles it drew.
TEST(ContactSheet, LevelsOfDetailAndRegionsChangeThePicture) {
  Fixture f = Open();
  inspect::ContactSheetRequest request = BindPoseCell(f);
  request.frames.clear();
  for (bool regions : {false, true}) {
    for (int lod : {0, 2}) request.frames.push_back({"", 0.0f, lod, regions});
  }
  const engine::Image sheet = inspect::RenderContactSheet(*f.device, request);
  ASSERT_EQ(sheet.width, 4 * kCell);
  for (int i = 0; i < 4; ++i) {
    EXPECT_GT(ForegroundPixels(sheet, i * kCell, 0, kCell, kCell), 300)
        << "cell " << i << " shows no character";
  }
  EXPECT_GT(CellDifference(sheet, 0, 1, 4), 50) << "level 2 looks like level 0";
  EXPECT_GT(CellDifference(sheet, 2, 3, 4), 50) << "level 2's edges look like level 0's";
  EXPECT_GT(CellDifference(sheet, 0, 2, 4), 300) << "the regions look like the textured mesh";

  // The authored model draws the same as its level 0.
  request.frames = {inspect::SheetFrame{}, inspect::SheetFrame{"", 0.0f, 0, false}};
  const engine::Image same = inspect::RenderContactSheet(*f.device, request);
  EXPECT_EQ(CellDifference(same, 0, 1, 2), 0);

  request.frames = {inspect::SheetFrame{"", 0.0f, engine::kLodLevels, false}};
  EXPECT_THROW(inspect::RenderContactSheet(*f.device, request), std::runtime_error);
}

// A close-up (zoom 3 at the chest's height) fills more of the cell than the whole figure does.
TEST(ContactSheet, ACloseUpFillsMoreOfTheCell) {
  Fixture f = Open();
  inspect::ContactSheetRequest request = BindPoseCell(f);
  const engine::Image whole = inspect::RenderContactSheet(*f.device, request);
  request.picture.zoom = 3.0f;
  request.picture.focus.y = 0.75f;
  const engine::Image closeUp = inspect::RenderContactSheet(*f.device, request);
  EXPECT_GT(ForegroundPixels(closeUp, 0, 0, kCell, kCell),
            2 * ForegroundPixels(whole, 0, 0, kCell, kCell));
}

TEST(ContactSheet, RejectsBadRequests) {
  Fixture f = Open();
  inspect::ContactSheetRequest request;
  request.model = f.hero;
  EXPECT_THROW(inspect::RenderContactSheet(*f.device, request), std::runtime_error);  // no frames
  request.frames = {inspect::SheetFrame{"no such clip", 0.0f}};
  EXPECT_THROW(inspect::RenderContactSheet(*f.device, request), std::runtime_error);
  request.frames = {inspect::SheetFrame{}};
  request.cellWidth = 8;
  EXPECT_THROW(inspect::RenderContactSheet(*f.device, request), std::runtime_error);
}

TEST(ContactSheet, FrameLabelsAndEvenTimes) {
  engine::AnimationData clip;
  clip.name = "walk";
  clip.duration = 1.0f;
  const std::vector<inspect::SheetFrame> frames = inspect::EvenFrames(clip, 4);
  ASSERT_EQ(frames.size(), 4u);
  EXPECT_FLOAT_EQ(frames[3].time, 0.75f);
  EXPECT_EQ(inspect::FrameLabel(frames[1]), "walk  0.250 s");
  EXPECT_EQ(inspect::FrameLabel(inspect::SheetFrame{}), "bind pose");
  EXPECT_EQ(inspect::FrameLabel(inspect::SheetFrame{"walk", 0.25f, 1, true}, 1800), "L1 1800 tris");
}

}  // namespace
