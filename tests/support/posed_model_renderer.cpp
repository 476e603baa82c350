#include "support/posed_model_renderer.h"

#include <stdexcept>

#include "engine/animation/animated_model.h"
#include "engine/animation/bone_attachment.h"
#include "engine/graphics/gl.h"
#include "engine/graphics/gpu_model.h"
#include "support/headless_device.h"
#include "support/image_compare.h"
#include "tools/inspect/posed_model_renderer.h"

namespace testing_support {
namespace {

// The palette that places a static prop's own nodes: absolute bind transforms of its bones.
std::vector<glm::mat4> BindPalette(const engine::ModelData& model) {
  engine::AnimatedModel posed(nullptr);
  posed.Load(std::shared_ptr<const engine::ModelData>(&model, [](const engine::ModelData*) {}));
  posed.UpdateAnimation();
  return posed.BonesAnimation();
}

}  // namespace

engine::Image RenderPosedModel(engine::GraphicsDevice& device, const PoseRequest& request) {
  // The character through the engine's renderer, framed by its own posed bounds.
  inspect::PosedModelRenderer renderer(request.model);
  const engine::Bounds bounds = renderer.Pose(request.clip, request.time);
  device.BeginFrame();
  renderer.Draw(device.Width(), device.Height(), bounds, inspect::PosePictureOptions());

  engine::AnimatedModelEffect& effect = renderer.Effect();
  for (const PropAttachment& attachment : request.props) {
    const engine::BoneAttachment socket =
        engine::AttachToBone(renderer.Character(), attachment.bone, glm::mat4(1.0f));
    if (socket.bone < 0) throw std::runtime_error("no bone named '" + attachment.bone + "'");
    engine::GpuModel prop(*attachment.prop, attachment.bone);
    const std::vector<glm::mat4> propPalette = BindPalette(*attachment.prop);
    effect.SetWorld(socket.World(renderer.Character(), glm::mat4(1.0f)));
    effect.SetBonePalette(propPalette.data(), propPalette.size());
    effect.Apply();
    prop.Draw(effect);
  }
  const std::string errors = engine::GlErrorString();
  if (!errors.empty()) throw std::runtime_error("GL errors: " + errors);
  return device.ReadPixels();
}

std::string RenderPosedAndCheckGolden(const PoseRequest& request, engine::Backend backend,
                                      const std::string& name) {
  auto device = MakeHeadlessDevice(backend, 256, 256);
  const engine::Image image = RenderPosedModel(*device, request);
  engine::SavePng(image, TestOutputPath(name + "_" + engine::BackendName(backend) + ".png"));
  return CheckGolden(image, name);
}

}  // namespace testing_support
