#pragma once
// WalkerGame: the demo. A lit, textured little world: a generated checker ground, a few props, the
// chapter's two omni lights (a warm key light and a cool light slowly orbiting) and ambient light.

#include <memory>
#include <vector>

#include "engine/core/game.h"
#include "engine/graphics/camera.h"
#include "engine/graphics/light_material.h"
#include "engine/graphics/mesh_buffer.h"
#include "engine/graphics/static_model_effect.h"
#include "engine/graphics/texture2d.h"
#include "game/options.h"

namespace walker {

class WalkerGame : public engine::Game {
 public:
  explicit WalkerGame(const Options& options);

  void LoadContent() override;
  void Update(const engine::GameTime& time) override;
  void Draw(const engine::GameTime& time) override;
  void UnloadContent() override;

 private:
  struct Prop {
    std::unique_ptr<engine::MeshBuffer> mesh;
    glm::mat4 world{1.0f};
    engine::LightMaterial material;
    const engine::Texture2D* texture = nullptr;
    glm::vec2 uvTile{1.0f};
  };

  Options options_;
  engine::Camera camera_;
  engine::SceneLights lights_;
  std::unique_ptr<engine::StaticModelEffect> staticEffect_;
  std::unique_ptr<engine::Texture2D> groundTexture_;
  std::unique_ptr<engine::Texture2D> crateTexture_;
  std::vector<Prop> props_;
};

}  // namespace walker
