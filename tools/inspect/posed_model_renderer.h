#pragma once
// PosedModelRenderer: draws one compiled model, posed at a clip time, into the device's current
// target, for pictures made without a game loop (contact sheets, the guide's figures, tests).
//
// It owns an AnimatedModel, the skinning effect, the model's GPU buffers and a DebugDraw. Pose()
// samples a clip (or the bind pose) and returns the bounds of the skinned vertices, computed on the
// CPU so that several poses can share one framing; Draw() clears the target, frames `framing` from
// a fixed three-quarter view (or a close-up of part of it), draws the skinned mesh and, on request,
// the skeleton on top or the weight heatmap of one bone instead of the lit colours, or its
// triangles' edges.
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/animation/animated_model.h"
#include "engine/content/model_data.h"
#include "engine/graphics/animated_model_effect.h"
#include "engine/graphics/camera.h"
#include "engine/graphics/debug_draw.h"
#include "engine/graphics/gpu_model.h"
#include "engine/graphics/model_framing.h"

namespace inspect {

struct PosePictureOptions {
  bool skeleton = false;   // bone lines and joint points over the mesh
  int heatmapBone = -1;    // >= 0: shade by how much this bone moves each pixel
  bool wireframe = false;  // the triangles' edges drawn over the mesh, in a darker shade of it
  glm::vec3 viewDirection{-0.45f, -0.25f, -1.0f};  // towards the model
  // > 1: a close-up, the camera that many times closer, looking at `focus` (fractions of the
  // framing box along each axis: 0.5, 0.75, 0.5 is the middle of its upper half).
  float zoom = 1.0f;
  glm::vec3 focus{0.5f};
  glm::vec4 background{0.16f, 0.18f, 0.22f, 1.0f};
};

class PosedModelRenderer {
 public:
  // Needs a current GL 3.3 context. Throws std::invalid_argument for an inconsistent skeleton.
  explicit PosedModelRenderer(std::shared_ptr<const engine::ModelData> model);

  // Poses the model: `clip` empty means the bind pose. Throws std::runtime_error naming an
  // unknown clip. Returns the bounds of the skinned vertices.
  engine::Bounds Pose(const std::string& clip, float time);

  // Draws the last pose, framed so that `framing` fills the view, at the device's size.
  void Draw(int width, int height, const engine::Bounds& framing,
            const PosePictureOptions& options);

  const engine::AnimatedModel& Character() const { return character_; }
  // The effect as the last Draw() left it (camera and lights set), for drawing more models, such
  // as props attached to bones, into the same picture.
  engine::AnimatedModelEffect& Effect() { return effect_; }
  // The camera of the last Draw().
  const engine::Camera& LastCamera() const { return camera_; }

 private:
  std::shared_ptr<const engine::ModelData> model_;
  engine::AnimatedModel character_;
  engine::AnimatedModelEffect effect_;
  engine::GpuModel gpuModel_;
  engine::DebugDraw debugDraw_;
  engine::Camera camera_;
  std::vector<glm::vec3> skinned_;
};

}  // namespace inspect
