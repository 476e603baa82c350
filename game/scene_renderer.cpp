#include "game/scene_renderer.h"

#include <algorithm>
#include <cmath>

#include "engine/graphics/gl.h"

namespace walker {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr int kShadowMapSize = 1024;
// The warm key light sits high, to the left of and behind the starting camera.
const glm::vec3 kKeyLightOffset(7.0f, 10.0f, -6.0f);

}  // namespace

SceneRenderer::SceneRenderer() {
  // A warm key light high in front, a cool fill light orbiting low; a blue-grey ambient.
  lights_.ambient = glm::vec3(0.4f, 0.42f, 0.48f);
  lights_.lights[0] = {kKeyLightOffset, glm::vec3(0.85f, 0.72f, 0.55f)};
  lights_.lights[1] = {glm::vec3(-6.0f, 3.5f, -2.0f), glm::vec3(0.3f, 0.4f, 0.62f)};
}

void SceneRenderer::Load(const CharacterRig& rig, const CharacterController& hero,
                         const TeachingView& teaching, GameCrowd& crowd, const World& world,
                         const CollisionWorld& collision, const Collectibles& gems,
                         bool crowdLevelsOfDetail) {
  rig_ = &rig;
  hero_ = &hero;
  teaching_ = &teaching;
  crowd_ = &crowd;
  world_ = &world;
  collision_ = &collision;
  gems_ = &gems;
  staticEffect_ = std::make_unique<engine::StaticModelEffect>();
  depthStaticEffect_ = std::make_unique<engine::StaticModelEffect>(true);
  animatedEffect_ = std::make_unique<engine::AnimatedModelEffect>();
  gpuModel_ =
      std::make_unique<engine::GpuModel>(rig.Data(), rig.Model().sourceName, crowdLevelsOfDetail);
  crowd.LoadGraphics();
  sky_ = std::make_unique<engine::SkyGradient>();
  blobShadow_ = std::make_unique<engine::BlobShadow>();
  shadowMap_ = std::make_unique<engine::ShadowMap>(kShadowMapSize);
  bindPosePalette_.assign(rig.Skeleton().BoneCount(), glm::mat4(1.0f));
}

void SceneRenderer::Unload() {
  blobShadow_.reset();
  shadowMap_.reset();
  sky_.reset();
  gpuModel_.reset();
  if (crowd_) crowd_->Unload();
  animatedEffect_.reset();
  staticEffect_.reset();
  depthStaticEffect_.reset();
}

void SceneRenderer::MoveLights(double gameTime) {
  const float angle = static_cast<float>(gameTime) * (2.0f * kPi / 14.0f);
  lights_.lights[1].position =
      hero_->Position() + glm::vec3(7.0f * std::cos(angle), 3.5f, 7.0f * std::sin(angle));
}

engine::Camera SceneRenderer::LightCamera() const {
  engine::Camera light;
  light.position = lights_.lights[0].position;
  light.target = hero_->Position();
  light.fovY = glm::radians(80.0f);  // about 11 m around the character at the key light's distance
  light.aspect = 1.0f;
  light.nearPlane = 2.0f;
  light.farPlane = 60.0f;
  return light;
}

void SceneRenderer::Draw(engine::GraphicsDevice& device, const engine::Camera& camera,
                         const SceneView& view) {
  const engine::Camera lightCamera = LightCamera();
  const glm::mat4 lightViewProjection = lightCamera.Projection() * lightCamera.View();
  crowd_->Partition(lightViewProjection, camera, static_cast<float>(device.Height()));
  // Each character's palette goes up once per frame; every pass then only picks its base.
  StagePalettes(view);
  ShadowPass(lightCamera, view);
  device.BeginFrame();  // back to the frame's own target and viewport
  MainPass(camera, lightViewProjection, view);
}

void SceneRenderer::StagePalettes(const SceneView& view) {
  engine::AnimatedModelEffect& effect = *animatedEffect_;
  const bool bindPose = view.view == DebugView::kBindPose;
  const auto stage = [&](const engine::AnimatedModel& model) {
    return bindPose ? effect.StagePalette(bindPosePalette_.data(), bindPosePalette_.size())
                    : effect.StagePalette(engine::RowsOf(model.AffinePalette().data()),
                                          model.BoneCount());
  };
  effect.BeginPalettes();
  heroPalette_ = stage(rig_->Animation());
  if (teaching_->Active()) snappedPalette_ = stage(teaching_->Snapped());
  effect.UploadPalettes();
}

void SceneRenderer::ShadowPass(const engine::Camera& light, const SceneView& view) {
  // Props and characters seen from the key light, depth only (depth_only.frag: nothing is shaded).
  // Both faces cast, so open meshes still block the light, except on closed surfaces (the props'
  // boxes and spheres, the crowd's closed parts), whose front faces hide their back faces from the
  // light as from the eye.
  shadowMap_->Begin();
  glDisable(GL_CULL_FACE);
  propsShadow_ = world_->DrawProps(*depthStaticEffect_, light, lights_, true);
  DrawCharacters(light, view, true);
  shadowMap_->End();
}

void SceneRenderer::MainPass(const engine::Camera& camera, const glm::mat4& lightViewProjection,
                             const SceneView& view) {
  glClearColor(0.7f, 0.8f, 0.9f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  const bool wireframe = view.view == DebugView::kWireframe;
  // Occluders before what they hide: the depth test then rejects hidden ground and sky pixels
  // before they are shaded, which is most of a software renderer's frame. Props come first, the
  // costly ground next, and the sky last, at the far plane, fills only what is left.
  if (wireframe) glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  propsMain_ = world_->DrawProps(*staticEffect_, camera, lights_);
  if (view.gems) world_->DrawGems(*staticEffect_, camera, lights_, *gems_, view.time);
  world_->DrawGround(camera, lights_, *shadowMap_, lightViewProjection);
  if (wireframe) glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

  DrawBlobShadows(camera.Projection() * camera.View());

  // Open meshes and mirrored parts are common in downloaded characters: draw both faces.
  glDisable(GL_CULL_FACE);
  if (wireframe) glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  DrawCharacters(camera, view, false);
  if (wireframe) glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glEnable(GL_CULL_FACE);
  sky_->Draw(camera.View(), camera.Projection());
}

void SceneRenderer::DrawBlobShadows(const glm::mat4& viewProjection) {
  // Soft contact shadows under everything, also beyond the shadow map's reach.
  for (const World::ShadowSpot& spot : world_->ShadowSpots()) {
    blobShadow_->Draw(viewProjection, spot.center, glm::vec2(spot.radius), 0.2f);
  }
  const float footprint = 0.26f * rig_->Height();
  const glm::mat4 world = rig_->World(hero_->Position(), hero_->Heading());
  // The shadow follows the pelvis: it sways with the body, lies on the surface below it (a step,
  // a crate's top), and shrinks and fades as a jump lifts it.
  const glm::vec3 pelvis(world * rig_->Animation().BoneAbsolute(rig_->PelvisBone())[3]);
  const GroundHit below = collision_->GroundBelow(pelvis, pelvis.y + 1.0f);
  const float groundHeight = below.hit ? below.height : 0.0f;
  const float lift = std::max(0.0f, pelvis.y - groundHeight - rig_->PelvisRestHeight());
  const float shrink = 1.0f / (1.0f + 1.5f * lift);
  blobShadow_->Draw(viewProjection, pelvis, glm::vec2(footprint, footprint * 1.1f) * shrink,
                    0.4f * shrink, groundHeight);
  crowd_->DrawShadows(*blobShadow_, viewProjection, footprint);
}

void SceneRenderer::DrawCharacters(const engine::Camera& camera, const SceneView& view,
                                   bool shadowPass) {
  const glm::mat4 world = rig_->World(hero_->Position(), hero_->Heading());
  DrawCharacter(heroPalette_, world, camera, view);
  crowd_->Draw(*gpuModel_, camera, lights_, shadowPass);
  if (teaching_->Active()) {
    DrawCharacter(snappedPalette_, teaching_->SnappedWorld(world), camera, view);
  }
}

void SceneRenderer::DrawCharacter(int paletteBase, const glm::mat4& world,
                                  const engine::Camera& camera, const SceneView& view) {
  engine::AnimatedModelEffect& effect = *animatedEffect_;
  effect.SetView(camera.View());
  effect.SetProjection(camera.Projection());
  effect.SetWorld(world);
  effect.SetDebugBone(view.view == DebugView::kWeights ? view.debugBone : -1);
  effect.SetLights(lights_, camera.position);
  effect.UsePalette(paletteBase);
  gpuModel_->Draw(effect);
}

}  // namespace walker
