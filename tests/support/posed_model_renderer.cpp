#include "support/posed_model_renderer.h"

#include <stdexcept>

#include "engine/animation/animated_model.h"
#include "engine/animation/bone_attachment.h"
#include "engine/animation/cpu_skinning.h"
#include "engine/graphics/animated_model_effect.h"
#include "engine/graphics/gl.h"
#include "engine/graphics/gpu_model.h"
#include "engine/graphics/model_framing.h"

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
  engine::AnimatedModel character(nullptr);
  character.Load(request.model);
  if (!request.clip.empty()) {
    if (!character.Play(request.clip, true)) {
      throw std::runtime_error("no clip named '" + request.clip + "'");
    }
    character.Seek(request.time);
  }
  character.UpdateAnimation();
  const auto& palette = character.BonesAnimation();

  std::vector<glm::vec3> positions(request.model->vertices.size());
  engine::SkinVertices(request.model->vertices.data(), positions.size(), palette.data(),
                       palette.size(), positions.data(), nullptr);
  const engine::Bounds bounds = engine::BoundsOf(positions.data(), positions.size());
  engine::Camera camera;
  camera.aspect = static_cast<float>(device.Width()) / device.Height();
  engine::FrameBounds(bounds, glm::vec3(-0.45f, -0.25f, -1.0f), &camera);
  const float radius = bounds.Radius();
  engine::SceneLights lights;
  lights.ambient = glm::vec3(0.25f);
  lights.lights[0] = {bounds.Center() + radius * glm::vec3(2.0f, 3.0f, 4.0f), glm::vec3(0.85f, 0.8f, 0.7f)};
  lights.lights[1] = {bounds.Center() + radius * glm::vec3(-4.0f, 1.0f, 1.0f), glm::vec3(0.3f, 0.35f, 0.55f)};

  engine::AnimatedModelEffect effect;
  engine::GpuModel gpuModel(*request.model, "model");
  device.BeginFrame();
  glClearColor(0.16f, 0.18f, 0.22f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  effect.SetView(camera.View());
  effect.SetProjection(camera.Projection());
  effect.SetWorld(glm::mat4(1.0f));
  effect.SetBonePalette(palette.data(), palette.size());
  effect.Apply();
  effect.Lighting().SetLights(lights, camera.position);
  gpuModel.Draw(effect);
  for (const PropAttachment& attachment : request.props) {
    const engine::BoneAttachment socket = engine::AttachToBone(character, attachment.bone, glm::mat4(1.0f));
    if (socket.bone < 0) throw std::runtime_error("no bone named '" + attachment.bone + "'");
    engine::GpuModel prop(*attachment.prop, attachment.bone);
    const std::vector<glm::mat4> propPalette = BindPalette(*attachment.prop);
    effect.SetWorld(socket.World(character, glm::mat4(1.0f)));
    effect.SetBonePalette(propPalette.data(), propPalette.size());
    effect.Apply();
    prop.Draw(effect);
  }
  const std::string errors = engine::GlErrorString();
  if (!errors.empty()) throw std::runtime_error("GL errors: " + errors);
  return device.ReadPixels();
}

}  // namespace testing_support
