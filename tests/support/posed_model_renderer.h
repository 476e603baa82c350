#pragma once
// Renders a compiled model posed at a clip time through the engine's animated-model effect, framed
// by its posed bounds: the picture the real-model screenshot tests compare. The character is drawn
// by inspect::PosedModelRenderer; this adds props attached to bones.

#include <memory>
#include <string>
#include <vector>

#include "engine/content/model_data.h"
#include "engine/graphics/graphics_device.h"

namespace testing_support {

struct PropAttachment {
  std::shared_ptr<const engine::ModelData> prop;
  std::string bone;
};

struct PoseRequest {
  std::shared_ptr<const engine::ModelData> model;
  std::string clip;  // empty: the bind pose
  float time = 0.0f;
  std::vector<PropAttachment> props;
};

// Draws into the device's current target and returns the pixels.
engine::Image RenderPosedModel(engine::GraphicsDevice& device, const PoseRequest& request);

// The screenshot tests' common step: renders `request` at 256x256 on a headless `backend`, saves
// it as build/test-output/NAME_BACKEND.png, and compares it with the golden NAME. Returns "" on a
// match, else CheckGolden()'s description of the failure.
std::string RenderPosedAndCheckGolden(const PoseRequest& request, engine::Backend backend,
                                      const std::string& name);

}  // namespace testing_support
