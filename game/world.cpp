#include "game/world.h"

#include "game/collectibles.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <stb/stb_perlin.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "engine/graphics/closed_surface.h"
#include "engine/graphics/frustum.h"
#include "engine/graphics/gl.h"
#include "engine/graphics/primitives.h"

namespace walker {
namespace {

// Tileable fractal noise in about [-1, 1]: `period` noise cells across the texture.
float TiledNoise(float u, float v, int period, int octaves, int seed) {
  float sum = 0.0f, amplitude = 1.0f, norm = 0.0f;
  int p = period;
  for (int o = 0; o < octaves && p <= 256; ++o) {
    sum += amplitude * stb_perlin_noise3_seed(u * p, v * p, 0.5f + o, p, p, 0, seed + o);
    norm += amplitude;
    amplitude *= 0.5f;
    p *= 2;
  }
  return sum / norm;
}

uint8_t ToByte(float value) {
  return static_cast<uint8_t>(std::clamp(value, 0.0f, 1.0f) * 255.0f + 0.5f);
}

template <typename Shade>
std::vector<uint8_t> Paint(int size, Shade shade) {
  std::vector<uint8_t> pixels(static_cast<size_t>(size) * size * 4);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const glm::vec3 c = shade((x + 0.5f) / size, (y + 0.5f) / size);
      uint8_t* p = &pixels[(static_cast<size_t>(y) * size + x) * 4];
      p[0] = ToByte(c.r);
      p[1] = ToByte(c.g);
      p[2] = ToByte(c.b);
      p[3] = 255;
    }
  }
  return pixels;
}

}  // namespace

std::vector<uint8_t> PaintGrass(int size) {
  return Paint(size, [](float u, float v) {
    const float broad = TiledNoise(u, v, 2, 3, 11);
    const float blades = TiledNoise(u, v, 32, 2, 23);
    const float patches = TiledNoise(u, v, 4, 2, 37);
    glm::vec3 grass = glm::mix(glm::vec3(0.23f, 0.40f, 0.16f), glm::vec3(0.40f, 0.55f, 0.22f),
                               0.5f + 0.5f * broad);
    grass *= 0.9f + 0.18f * blades;
    // Worn, earthy patches where the low-frequency noise peaks.
    const float dirt = std::clamp((patches - 0.35f) * 4.0f, 0.0f, 1.0f);
    return glm::mix(grass, glm::vec3(0.45f, 0.38f, 0.26f) * (0.9f + 0.2f * blades), dirt * 0.7f);
  });
}

std::vector<uint8_t> PaintPlanks(int size) {
  return Paint(size, [](float u, float v) {
    const float plank = std::floor(v * 5.0f);
    const float inPlank = v * 5.0f - plank;
    const float grain = TiledNoise(u * 0.25f, v, 8, 3, 5 + static_cast<int>(plank));
    glm::vec3 wood = glm::vec3(0.62f, 0.43f, 0.24f) * (0.85f + 0.25f * grain);
    wood *= 0.92f + 0.08f * std::sin(plank * 2.7f);
    // Dark seams between planks and a frame around the face.
    const float seam = std::min(inPlank, 1.0f - inPlank);
    const float frame = std::min(std::min(u, 1.0f - u), std::min(v, 1.0f - v));
    if (seam < 0.04f) wood *= 0.55f;
    if (frame < 0.07f) wood = glm::vec3(0.42f, 0.28f, 0.15f) * (0.9f + 0.2f * grain);
    return wood;
  });
}

std::vector<uint8_t> PaintStone(int size) {
  return Paint(size, [](float u, float v) {
    const float row = std::floor(v * 4.0f);
    const float shifted = u * 2.0f + (static_cast<int>(row) % 2) * 0.5f;
    const float bx = shifted - std::floor(shifted), by = v * 4.0f - row;
    const float mortar = std::min(std::min(bx, 1.0f - bx) * 2.0f, std::min(by, 1.0f - by));
    const float n = TiledNoise(u, v, 16, 3, 71);
    glm::vec3 stone = glm::vec3(0.62f, 0.6f, 0.56f) * (0.85f + 0.2f * n);
    if (mortar < 0.05f) stone = glm::vec3(0.42f, 0.4f, 0.37f);
    return stone;
  });
}

std::vector<uint8_t> PaintBark(int size) {
  return Paint(size, [](float u, float v) {
    const float streaks = TiledNoise(u, v * 0.125f, 16, 3, 91);
    return glm::vec3(0.36f, 0.25f, 0.16f) * (0.75f + 0.35f * streaks);
  });
}

const engine::MeshBuffer* World::AddMesh(const engine::MeshGeometry& geometry) {
  meshes_.push_back(std::make_unique<engine::MeshBuffer>(geometry.vertices, geometry.indices));
  engine::Box bounds{glm::vec3(0.0f), glm::vec3(0.0f)};
  if (!geometry.vertices.empty()) bounds.min = bounds.max = geometry.vertices[0].position;
  for (const engine::SkinnedVertex& vertex : geometry.vertices) {
    bounds.min = glm::min(bounds.min, vertex.position);
    bounds.max = glm::max(bounds.max, vertex.position);
  }
  meshBounds_.push_back(bounds);
  meshClosed_.push_back(engine::IsClosedSurface(geometry.vertices.data(), geometry.indices.data(),
                                                geometry.indices.size()));
  return meshes_.back().get();
}

void World::AddProp(const engine::MeshBuffer* mesh, const glm::mat4& world, const glm::vec3& color,
                    const engine::Texture2D* texture, glm::vec2 uvTile, float specular) {
  Prop prop;
  prop.mesh = mesh;
  prop.world = world;
  prop.material.diffuseColor = glm::vec4(color, 1.0f);
  prop.material.specularColor = glm::vec3(specular);
  prop.material.specularPower = 24.0f;
  prop.texture = texture;
  prop.uvTile = uvTile;
  for (size_t i = 0; i < meshes_.size(); ++i) {
    if (meshes_[i].get() != mesh) continue;
    prop.bounds = engine::TransformBox(world, meshBounds_[i]);
    // A mirroring matrix would turn the surface inside out.
    prop.closed = meshClosed_[i] && glm::determinant(glm::mat3(world)) > 0.0f;
  }
  props_.push_back(prop);
}

void World::Load() {
  auto texture = [this](int size, std::vector<uint8_t> (*paint)(int)) {
    const std::vector<uint8_t> pixels = paint(size);
    textures_.push_back(std::make_unique<engine::Texture2D>(size, size, pixels.data()));
    return textures_.back().get();
  };
  const engine::Texture2D* grass = texture(512, PaintGrass);
  const engine::Texture2D* planks = texture(256, PaintPlanks);
  const engine::Texture2D* stone = texture(256, PaintStone);
  const engine::Texture2D* bark = texture(128, PaintBark);

  // One quad: the ground is lit per pixel and its inputs are linear across the plane, so a grid
  // would only add triangles, which a software renderer sets up and bins one by one.
  const engine::MeshBuffer* ground = AddMesh(engine::MakeGroundPlane(200.0f, 1));
  const engine::MeshBuffer* cube = AddMesh(engine::MakeBox(glm::vec3(0.0f), glm::vec3(1.0f)));
  cube_ = cube;
  const engine::MeshBuffer* ball = AddMesh(engine::MakeSphere(glm::vec3(0.0f), 1.0f, 24, 14));

  // One texture repeat every 6 m: the ground's UVs run one unit per metre.
  AddProp(ground, glm::mat4(1.0f), glm::vec3(1.0f), grass, glm::vec2(1.0f / 6.0f), 0.04f);
  groundProp_ = props_.back();
  props_.pop_back();
  ground_ = std::make_unique<GroundProgram>();

  // The props, from the same layout the colliders are built from.
  layout_ = MakeWorldLayout();
  for (const PropPlacement& prop : layout_.props) {
    const engine::Texture2D* surface = prop.surface == PropSurface::kPlanks  ? planks
                                       : prop.surface == PropSurface::kStone ? stone
                                       : prop.surface == PropSurface::kBark  ? bark
                                                                             : nullptr;
    AddProp(prop.shape == PropShape::kSphere ? ball : cube, PropWorldMatrix(prop), prop.color,
            surface, prop.uvTile, prop.specular);
  }
}

void World::DrawGround(const engine::Camera& camera, const engine::SceneLights& lights,
                       const engine::ShadowMap& shadow,
                       const glm::mat4& lightViewProjection) const {
  const GroundProgram& g = *ground_;
  g.program.Use();
  const glm::mat4 viewProjection = camera.Projection() * camera.View();
  glUniformMatrix4fv(g.world, 1, GL_FALSE, glm::value_ptr(groundProp_.world));
  glUniformMatrix4fv(g.worldViewProjection, 1, GL_FALSE,
                     glm::value_ptr(viewProjection * groundProp_.world));
  glUniformMatrix4fv(g.lightViewProjection, 1, GL_FALSE, glm::value_ptr(lightViewProjection));
  glUniform1i(g.shadowMap, 1);
  glUniform1f(g.shadowTexel, 1.0f / static_cast<float>(shadow.Size()));
  glUniform1f(g.shadowDarkness, 0.8f);
  shadow.Bind(1);
  g.lighting.SetLights(lights, camera.position);
  g.lighting.SetMaterial(groundProp_.material);
  g.lighting.SetTexture(groundProp_.texture, groundProp_.uvTile);
  groundProp_.mesh->Bind();
  groundProp_.mesh->DrawAll();
}

size_t World::DrawProps(engine::StaticModelEffect& effect, const engine::Camera& camera,
                        const engine::SceneLights& lights, bool cullClosedBackFaces) const {
  const engine::Frustum frustum(camera.Projection() * camera.View());
  size_t drawn = 0;
  effect.Begin(camera, lights);
  for (const Prop& prop : props_) {
    if (culling_ && !frustum.Intersects(prop.bounds)) continue;
    ++drawn;
    effect.SetWorld(prop.world);
    effect.Lighting().SetMaterial(prop.material);
    effect.Lighting().SetTexture(prop.texture, prop.uvTile);
    if (cullClosedBackFaces) {
      if (prop.closed) {
        glEnable(GL_CULL_FACE);
      } else {
        glDisable(GL_CULL_FACE);
      }
    }
    prop.mesh->Bind();
    prop.mesh->DrawAll();
  }
  if (cullClosedBackFaces) glDisable(GL_CULL_FACE);
  return drawn;
}

void World::DrawGems(engine::StaticModelEffect& effect, const engine::Camera& camera,
                     const engine::SceneLights& lights, const Collectibles& gems,
                     float time) const {
  if (!cube_) return;
  engine::LightMaterial gold;
  gold.diffuseColor = glm::vec4(1.0f, 0.8f, 0.25f, 1.0f);
  gold.specularColor = glm::vec3(0.9f, 0.8f, 0.5f);
  gold.specularPower = 32.0f;
  effect.Begin(camera, lights);
  effect.Lighting().SetMaterial(gold);
  effect.Lighting().SetTexture(nullptr, glm::vec2(1.0f));
  cube_->Bind();
  for (int i = 0; i < gems.Count(); ++i) {
    if (gems.Taken(i)) continue;
    const float phase = time * 2.0f + static_cast<float>(i);
    glm::mat4 m = glm::translate(glm::mat4(1.0f),
                                 gems.Position(i) + glm::vec3(0.0f, 0.08f * std::sin(phase), 0.0f));
    m = glm::rotate(m, phase, glm::vec3(0, 1, 0));
    m = glm::rotate(m, 0.7853982f, glm::vec3(1, 0, 1) * 0.70710678f);  // stood on a corner
    effect.SetWorld(glm::scale(m, glm::vec3(0.28f)));
    cube_->DrawAll();
  }
}

void World::Unload() {
  ground_.reset();
  cube_ = nullptr;
  groundProp_ = Prop{};
  props_.clear();
  layout_ = WorldLayout{};
  meshes_.clear();
  meshBounds_.clear();
  meshClosed_.clear();
  textures_.clear();
}

}  // namespace walker
