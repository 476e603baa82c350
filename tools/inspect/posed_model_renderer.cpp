#include "tools/inspect/posed_model_renderer.h"

#include <algorithm>
#include <stdexcept>

#include "engine/animation/cpu_skinning.h"
#include "engine/graphics/gl.h"

namespace inspect {

PosedModelRenderer::PosedModelRenderer(std::shared_ptr<const engine::ModelData> model)
    : model_(std::move(model)),
      character_(nullptr),
      gpuModel_(*model_, "posed model"),
      skinned_(model_->vertices.size()) {
  character_.Load(model_);
}

engine::Bounds PosedModelRenderer::Pose(const std::string& clip, float time) {
  if (clip.empty()) {
    character_.Stop();
  } else {
    if (!character_.Play(clip, true)) throw std::runtime_error("no clip named '" + clip + "'");
    character_.Seek(time);
  }
  character_.UpdateAnimation();
  const std::vector<glm::mat4>& palette = character_.BonesAnimation();
  engine::SkinVertices(model_->vertices.data(), skinned_.size(), palette.data(), palette.size(),
                       skinned_.data(), nullptr);
  return engine::BoundsOf(skinned_.data(), skinned_.size());
}

void PosedModelRenderer::Draw(int width, int height, const engine::Bounds& framing,
                              const PosePictureOptions& options) {
  camera_.aspect = static_cast<float>(width) / static_cast<float>(height);
  engine::FrameBounds(framing, options.viewDirection, &camera_);
  const float radius = framing.Radius();
  if (options.zoom > 1.0f) {
    const glm::vec3 forward = glm::normalize(camera_.target - camera_.position);
    const float distance = glm::length(camera_.target - camera_.position) / options.zoom;
    camera_.target = framing.min + options.focus * (framing.max - framing.min);
    camera_.position = camera_.target - forward * distance;
    camera_.nearPlane = std::max(distance - 2.0f * radius, distance * 0.01f);
  }
  engine::SceneLights lights;
  lights.ambient = glm::vec3(0.25f);
  lights.lights[0] = {framing.Center() + radius * glm::vec3(2.0f, 3.0f, 4.0f),
                      glm::vec3(0.85f, 0.8f, 0.7f)};
  lights.lights[1] = {framing.Center() + radius * glm::vec3(-4.0f, 1.0f, 1.0f),
                      glm::vec3(0.3f, 0.35f, 0.55f)};

  glClearColor(options.background.r, options.background.g, options.background.b,
               options.background.a);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  effect_.SetView(camera_.View());
  effect_.SetProjection(camera_.Projection());
  effect_.SetWorld(glm::mat4(1.0f));
  effect_.SetBonePaletteRows(RowsOf(character_.AffinePalette().data()), character_.BoneCount());
  effect_.SetDebugBone(options.heatmapBone);
  effect_.SetLights(lights, camera_.position);
  if (options.wireframe) {
    // The filled mesh goes a little back in depth so that its own edges pass the depth test and
    // hidden ones do not.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
  }
  gpuModel_.Draw(effect_);
  if (options.wireframe) {
    glDisable(GL_POLYGON_OFFSET_FILL);
    // Edges lit by ambient light alone: half of each surface's own colour.
    engine::SceneLights edgeLights;
    edgeLights.ambient = glm::vec3(0.5f);
    edgeLights.lights[0].color = edgeLights.lights[1].color = glm::vec3(0.0f);
    effect_.SetLights(edgeLights, camera_.position);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    gpuModel_.Draw(effect_);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  }

  if (options.skeleton) {
    const engine::AnimatedModelData& skeleton = model_->skeleton;
    debugDraw_.Skeleton(character_.BonesAbsolute().data(), skeleton.BonesParent().data(),
                        skeleton.BoneCount(), glm::mat4(1.0f), glm::vec4(1.0f, 0.85f, 0.2f, 1.0f),
                        glm::vec4(1.0f, 0.3f, 0.2f, 1.0f));
    debugDraw_.Flush(camera_.Projection() * camera_.View(), 9.0f, 4.0f);
  }
  const std::string errors = engine::GlErrorString();
  if (!errors.empty()) throw std::runtime_error("GL errors while drawing a pose: " + errors);
}

}  // namespace inspect
