#pragma once
// World: the static scene the character walks in: a generated grass ground, stone pillars,
// wooden crates, trees and rocks placed around the start for scale and parallax.
//
// Textures are painted procedurally at load time (value noise from stb_perlin), props are engine
// primitives with a world matrix and a LightMaterial each, placed by WorldLayout (a seeded
// generator, so screenshots are reproducible). Draw() makes no allocation.

#include <memory>
#include <vector>

#include "engine/content/bounding_box.h"
#include "engine/content/light_material.h"
#include "engine/graphics/camera.h"
#include "engine/graphics/lighting_uniforms.h"
#include "engine/graphics/mesh_buffer.h"
#include "engine/graphics/primitives.h"
#include "engine/graphics/scene_lights.h"
#include "engine/graphics/shader_program.h"
#include "engine/graphics/shadow_map.h"
#include "engine/graphics/static_model_effect.h"
#include "engine/graphics/texture2d.h"
#include "game/world_layout.h"

namespace walker {

class Collectibles;

// Pixels of the generated textures (RGBA8, top row first), exposed for tests.
std::vector<uint8_t> PaintGrass(int size);
std::vector<uint8_t> PaintPlanks(int size);
std::vector<uint8_t> PaintStone(int size);
std::vector<uint8_t> PaintBark(int size);

class World {
 public:
  void Load();
  // The props, through the static-model effect (also used for the shadow pass: give it the
  // light's camera). With culling on, props whose box lies outside `camera`'s frustum are
  // skipped. Face culling is the caller's, unless `cullClosedBackFaces`: then the back faces of
  // props whose mesh is a closed surface are culled and the rest drawn two-sided, culling left off
  // (the shadow pass). Returns how many were drawn.
  size_t DrawProps(engine::StaticModelEffect& effect, const engine::Camera& camera,
                   const engine::SceneLights& lights, bool cullClosedBackFaces = false) const;
  // The gems not yet taken: small gold cubes, turning and bobbing with `time` (seconds).
  void DrawGems(engine::StaticModelEffect& effect, const engine::Camera& camera,
                const engine::SceneLights& lights, const Collectibles& gems, float time) const;
  void SetCulling(bool enabled) { culling_ = enabled; }
  size_t PropCount() const { return props_.size(); }
  // The ground, receiving the key light's shadow from `shadow` (rendered with
  // `lightViewProjection`).
  void DrawGround(const engine::Camera& camera, const engine::SceneLights& lights,
                  const engine::ShadowMap& shadow, const glm::mat4& lightViewProjection) const;
  void Unload();

  // Ground positions of props that get a blob shadow, with their radius.
  using ShadowSpot = walker::ShadowSpot;
  const std::vector<ShadowSpot>& ShadowSpots() const { return layout_.shadows; }
  // What Load() placed: the same list the colliders are built from.
  const WorldLayout& Layout() const { return layout_; }

 private:
  struct Prop {
    const engine::MeshBuffer* mesh = nullptr;
    glm::mat4 world{1.0f};
    engine::LightMaterial material;
    const engine::Texture2D* texture = nullptr;
    glm::vec2 uvTile{1.0f};
    engine::Box bounds;   // world space, for culling
    bool closed = false;  // its mesh is a closed surface (closed_surface.h)
  };
  const engine::MeshBuffer* AddMesh(const engine::MeshGeometry& geometry);
  void AddProp(const engine::MeshBuffer* mesh, const glm::mat4& world, const glm::vec3& color,
               const engine::Texture2D* texture, glm::vec2 uvTile = glm::vec2(1.0f),
               float specular = 0.1f);

  struct GroundProgram {
    engine::ShaderProgram program{"shadowed_ground.vert", "shadowed_ground.frag"};
    engine::LightingUniforms lighting{program};
    int world = program.Location("matW"), worldViewProjection = program.Location("matWVP");
    int lightViewProjection = program.Location("matLightVP");
    int shadowMap = program.Location("shadowMap"), shadowTexel = program.Location("shadowTexel");
    int shadowDarkness = program.Location("shadowDarkness");
  };
  std::unique_ptr<GroundProgram> ground_;
  const engine::MeshBuffer* cube_ = nullptr;
  Prop groundProp_;
  std::vector<std::unique_ptr<engine::MeshBuffer>> meshes_;
  std::vector<engine::Box> meshBounds_;  // model space, one per mesh in meshes_
  std::vector<bool> meshClosed_;         // one per mesh in meshes_
  bool culling_ = true;
  std::vector<std::unique_ptr<engine::Texture2D>> textures_;
  std::vector<Prop> props_;
  WorldLayout layout_;
};

}  // namespace walker
