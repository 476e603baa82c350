#include "engine/graphics/static_model_effect.h"

#include <glm/gtc/type_ptr.hpp>

#include "engine/graphics/gl.h"

namespace engine {

StaticModelEffect::StaticModelEffect(bool depthOnly)
    : program_("static_model.vert", depthOnly ? "depth_only.frag" : "static_model.frag"),
      lighting_(program_),
      world_(program_.Location("matW")),
      worldViewProjection_(program_.Location("matWVP")) {}

void StaticModelEffect::Begin(const Camera& camera, const SceneLights& lights) {
  program_.Use();
  viewProjection_ = camera.Projection() * camera.View();
  lighting_.SetLights(lights, camera.position);
}

void StaticModelEffect::SetWorld(const glm::mat4& world) {
  const glm::mat4 worldViewProjection = viewProjection_ * world;
  glUniformMatrix4fv(world_, 1, GL_FALSE, glm::value_ptr(world));
  glUniformMatrix4fv(worldViewProjection_, 1, GL_FALSE, glm::value_ptr(worldViewProjection));
}

}  // namespace engine
