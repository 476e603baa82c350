#include "game/walker_game.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/graphics/gl.h"
#include "engine/graphics/primitives.h"

namespace walker {

WalkerGame::WalkerGame(const Options& options) : engine::Game(options.game), options_(options) {
  lights_.ambient = glm::vec3(0.18f, 0.2f, 0.24f);
  lights_.lights[0] = {glm::vec3(4.0f, 6.0f, 5.0f), glm::vec3(1.0f, 0.86f, 0.7f)};
  lights_.lights[1] = {glm::vec3(-5.0f, 3.0f, -2.0f), glm::vec3(0.35f, 0.45f, 0.7f)};
  camera_.position = glm::vec3(0.0f, 3.0f, 7.0f);
  camera_.target = glm::vec3(0.0f, 0.8f, 0.0f);
}

void WalkerGame::LoadContent() {
  staticEffect_ = std::make_unique<engine::StaticModelEffect>();
  const uint8_t grassA[3] = {92, 128, 70}, grassB[3] = {78, 112, 60};
  groundTexture_ = engine::Texture2D::Checker(256, 8, grassA, grassB);
  const uint8_t woodA[3] = {170, 120, 70}, woodB[3] = {140, 95, 55};
  crateTexture_ = engine::Texture2D::Checker(128, 4, woodA, woodB);

  auto addProp = [this](const engine::MeshGeometry& geometry, const glm::mat4& world,
                        const glm::vec4& color, const engine::Texture2D* texture, glm::vec2 tile) {
    Prop prop;
    prop.mesh = std::make_unique<engine::MeshBuffer>(geometry.vertices, geometry.indices);
    prop.world = world;
    prop.material.diffuseColor = color;
    prop.texture = texture;
    prop.uvTile = tile;
    props_.push_back(std::move(prop));
  };
  addProp(engine::MakeGroundPlane(60.0f, 30), glm::mat4(1.0f), glm::vec4(1.0f), groundTexture_.get(),
          glm::vec2(0.5f));
  addProp(engine::MakeBox(glm::vec3(0.0f, 0.5f, 0.0f), glm::vec3(1.0f)), glm::mat4(1.0f),
          glm::vec4(1.0f), crateTexture_.get(), glm::vec2(1.0f));
  addProp(engine::MakeSphere(glm::vec3(2.0f, 0.6f, -1.0f), 0.6f, 32, 16), glm::mat4(1.0f),
          glm::vec4(0.8f, 0.3f, 0.25f, 1.0f), nullptr, glm::vec2(1.0f));
  engine::Game::LoadContent();
}

void WalkerGame::UnloadContent() {
  engine::Game::UnloadContent();
  props_.clear();
  groundTexture_.reset();
  crateTexture_.reset();
  staticEffect_.reset();
}

void WalkerGame::Update(const engine::GameTime& time) {
  // The cool light circles the scene once every 12 seconds of game time.
  const float angle = static_cast<float>(time.total) * (2.0f * 3.14159265f / 12.0f);
  lights_.lights[1].position = glm::vec3(6.0f * std::cos(angle), 3.0f, 6.0f * std::sin(angle));
  engine::Game::Update(time);
}

void WalkerGame::Draw(const engine::GameTime& time) {
  auto& device = Device();
  if (device.Width() == 0 || device.Height() == 0) return;  // minimised
  camera_.aspect = static_cast<float>(device.Width()) / device.Height();
  glClearColor(0.55f, 0.7f, 0.88f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  staticEffect_->Begin(camera_, lights_);
  for (const Prop& prop : props_) {
    staticEffect_->SetWorld(prop.world);
    staticEffect_->Lighting().SetMaterial(prop.material);
    staticEffect_->Lighting().SetTexture(prop.texture, prop.uvTile);
    prop.mesh->Bind();
    prop.mesh->DrawAll();
  }
  engine::Game::Draw(time);
}

}  // namespace walker
