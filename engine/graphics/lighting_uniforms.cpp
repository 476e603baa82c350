#include "engine/graphics/lighting_uniforms.h"

#include <glm/gtc/type_ptr.hpp>

#include "engine/graphics/gl.h"
#include "engine/graphics/shader_program.h"
#include "engine/graphics/texture2d.h"

namespace engine {

LightingUniforms::LightingUniforms(const ShaderProgram& program)
    : ambient_(program.Location("ambientLightColor")),
      light1Position_(program.Location("light1Position")),
      light1Color_(program.Location("light1Color")),
      light2Position_(program.Location("light2Position")),
      light2Color_(program.Location("light2Color")),
      eye_(program.Location("eyePosition")),
      diffuse_(program.Location("diffuseColor")),
      specular_(program.Location("specularColor")),
      specularPower_(program.Location("specularPower")),
      sampler_(program.Location("diffuseTexture")),
      textureEnabled_(program.Location("diffuseTextureEnabled")),
      uvTile_(program.Location("uvTile")) {}

void LightingUniforms::SetLights(const SceneLights& lights, const glm::vec3& eyePosition) const {
  glUniform3fv(ambient_, 1, glm::value_ptr(lights.ambient));
  glUniform3fv(light1Position_, 1, glm::value_ptr(lights.lights[0].position));
  glUniform3fv(light1Color_, 1, glm::value_ptr(lights.lights[0].color));
  glUniform3fv(light2Position_, 1, glm::value_ptr(lights.lights[1].position));
  glUniform3fv(light2Color_, 1, glm::value_ptr(lights.lights[1].color));
  glUniform3fv(eye_, 1, glm::value_ptr(eyePosition));
}

void LightingUniforms::SetMaterial(const LightMaterial& material) const {
  glUniform4fv(diffuse_, 1, glm::value_ptr(material.diffuseColor));
  glUniform3fv(specular_, 1, glm::value_ptr(material.specularColor));
  glUniform1f(specularPower_, material.specularPower);
}

void LightingUniforms::SetTexture(const Texture2D* texture, const glm::vec2& uvTile) const {
  glUniform1i(sampler_, 0);
  glUniform1i(textureEnabled_, texture ? 1 : 0);
  glUniform2fv(uvTile_, 1, glm::value_ptr(uvTile));
  if (texture) texture->Bind(0);
}

}  // namespace engine
