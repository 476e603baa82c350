#include "game/walker_game.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/animation/key_thinning.h"
#include "engine/animation/pose_blend.h"
#include "engine/content/image.h"
#include "engine/content/palette_limit.h"
#include "engine/graphics/gl.h"
#include "engine/graphics/heatmap_palette.h"
#include "engine/graphics/model_framing.h"
#include "game/key_help.h"
#include "game/stats_report.h"
#ifdef WALKER_HAS_IMGUI
#include <imgui.h>
#endif

namespace walker {
namespace {

constexpr float kPi = 3.14159265358979f;
// The hero's clips are authored to these ground speeds (metres per second).
constexpr float kHeroWalkSpeed = 1.4f;
constexpr float kHeroRunSpeed = 3.5f;
constexpr int kShadowMapSize = 1024;
// The warm key light sits high, to the left of and behind the starting camera.
const glm::vec3 kKeyLightOffset(7.0f, 10.0f, -6.0f);

}  // namespace

WalkerGame::WalkerGame(const Options& options)
    : engine::Game(options.game), options_(options), content_(DefaultContentDirectory()) {
  // Components and the game's own loading find the content through the service, as in XNA.
  Services().Add<engine::ContentManager>(&content_);
  // A warm key light high in front, a cool fill light orbiting low; a blue-grey ambient.
  lights_.ambient = glm::vec3(0.4f, 0.42f, 0.48f);
  lights_.lights[0] = {kKeyLightOffset, glm::vec3(0.85f, 0.72f, 0.55f)};
  lights_.lights[1] = {glm::vec3(-6.0f, 3.5f, -2.0f), glm::vec3(0.3f, 0.4f, 0.62f)};
}

WalkerGame::~WalkerGame() = default;

void WalkerGame::Initialize() {
  if (!options_.inputScript.empty()) {
    script_ = engine::InputScript::FromArgument(options_.inputScript);
  }
  if (GLFWwindow* window = Device().Window()) {
    glfwInput_ = std::make_unique<engine::GlfwInput>(window, &input_);
  }
  engine::Game::Initialize();
}

glm::mat4 WalkerGame::CharacterWorld(const glm::vec3& position, float heading) const {
  glm::mat4 world = glm::translate(glm::mat4(1.0f), position + glm::vec3(0.0f, modelLift_, 0.0f));
  world = glm::rotate(world, heading, glm::vec3(0.0f, 1.0f, 0.0f));
  return glm::scale(world, glm::vec3(modelScale_));
}

void WalkerGame::LoadContent() {
  engine::Game::LoadContent();
  model_ = LoadCharacterModel(options_.modelPath, Services().Get<engine::ContentManager>(),
                              options_.modelCache);
  if (!model_.cachePath.empty()) {
    std::printf("%s: %s %s\n", model_.sourceName.c_str(),
                model_.fromCache ? "loaded the compiled" : "compiled into",
                model_.cachePath.c_str());
  }
  if (options_.teachKeys > 0) {
    // For teaching only: the game's own copy gets sparse keys; the content file is untouched.
    auto thinned = std::make_shared<engine::ModelData>(*model_.data);
    for (engine::AnimationData& clip : thinned->skeleton.animations) {
      clip = engine::ThinKeys(clip, thinned->skeleton, options_.teachKeys);
    }
    model_.data = std::move(thinned);
  }
  const engine::ModelData& data = *model_.data;
  const engine::AnimatedModelData& skeleton = data.skeleton;
  if (skeleton.BoneCount() > engine::kMaxPaletteBones) {
    throw std::runtime_error(model_.sourceName + ": " + std::to_string(skeleton.BoneCount()) +
                             " bones, more than the palette's " +
                             std::to_string(engine::kMaxPaletteBones));
  }

  // Characters in other units (centimetres, inches) are brought to a human size.
  const float height = data.boundsMax.y - data.boundsMin.y;
  if (height > 0.0f && (height < 1.0f || height > 2.6f)) modelScale_ = 1.8f / height;
  modelLift_ = -data.boundsMin.y * modelScale_;

  animation_ = AddComponent<engine::AnimatedModel>();
  animation_->Load(model_.data);
  teaching_.Load(model_.data);
  clips_ =
      ResolveLocomotionClips(skeleton, {options_.idleClip, options_.walkClip, options_.runClip});

  // Ground speeds: the hero's are known; others are measured from the feet, in metres.
  if (model_.isDefaultHero) {
    tuning_.walkSpeed = kHeroWalkSpeed;
    tuning_.runSpeed = kHeroRunSpeed;
  } else {
    tuning_.walkSpeed =
        EstimateGroundSpeed(skeleton, clips_.walk, kHeroWalkSpeed / modelScale_) * modelScale_;
    tuning_.runSpeed =
        EstimateGroundSpeed(skeleton, clips_.run, kHeroRunSpeed / modelScale_) * modelScale_;
    // A run no faster than half again the walk is a failed estimate; assume a usual ratio.
    if (clips_.run < 0 || tuning_.runSpeed < 1.5f * tuning_.walkSpeed) {
      tuning_.runSpeed = tuning_.walkSpeed * (kHeroRunSpeed / kHeroWalkSpeed);
    }
  }
  std::printf("%s: %zu bones, %zu clips; walk %.2f m/s, run %.2f m/s\n", model_.sourceName.c_str(),
              skeleton.BoneCount(), skeleton.animations.size(), tuning_.walkSpeed,
              tuning_.runSpeed);

  posing_ = !options_.clipName.empty() || options_.poseTime.has_value();
  if (posing_) {
    int clip = options_.clipName.empty() ? (clips_.idle >= 0 ? clips_.idle : 0)
                                         : FindClipByName(skeleton, options_.clipName);
    if (clip < 0 || clip >= animation_->ClipCount()) {
      std::string list;
      for (const auto& a : skeleton.animations) list += (list.empty() ? "" : ", ") + a.name;
      throw std::runtime_error(model_.sourceName + ": no clip named '" + options_.clipName +
                               "'; its clips are: " + (list.empty() ? "(none)" : list));
    }
    animation_->Play(clip, true);
    if (options_.poseTime) {
      animation_->Seek(static_cast<float>(*options_.poseTime));
      animation_->Pause();
    }
    animation_->UpdateAnimation();
  } else {
    const int upperBody = FindUpperBodyBone(skeleton);
    locomotion_.Bind(
        animation_, clips_, tuning_.walkSpeed, tuning_.runSpeed,
        upperBody >= 0 ? engine::SubtreeMask(skeleton, upperBody) : std::vector<float>());
  }

  // A crowd stands in rows behind the start, each member with its own clip, phase and speed.
  if (options_.crowd > 0) {
    crowd_ = std::make_unique<engine::Crowd>(model_.data, options_.crowd);
    crowdWorkers_ = std::make_unique<engine::CrowdWorkers>(2);
    const int gaits[3] = {clips_.idle, clips_.walk, clips_.run};
    for (int i = 0; i < options_.crowd; ++i) {
      int clip = gaits[i % 3];
      if (clip < 0) clip = crowd_->ClipCount() > 0 ? i % crowd_->ClipCount() : -1;
      const glm::vec3 position((i % 10 - 4.5f) * 1.4f, 0.0f, -4.0f - (i / 10) * 1.8f);
      crowd_->Add(clip, 0.37f * i, 0.8f + 0.05f * (i % 9), CharacterWorld(position, 0.0f));
      crowdPositions_.push_back(position);
    }
  }

  // The debug view and heatmap bone asked for on the command line, resolved once here.
  debugView_ = options_.debugView;
  if (!options_.debugBone.empty()) {
    debugBone_ = animation_->BoneIndex(options_.debugBone);
    if (debugBone_ < 0) {
      throw std::runtime_error(model_.sourceName + ": no bone named '" + options_.debugBone + "'");
    }
  }

  staticEffect_ = std::make_unique<engine::StaticModelEffect>();
  animatedEffect_ = std::make_unique<engine::AnimatedModelEffect>();
  // The coarser levels are built only for a crowd, the one thing that draws them.
  gpuModel_ = std::make_unique<engine::GpuModel>(data, model_.sourceName,
                                                 options_.crowd > 0 && options_.levelsOfDetail);
  if (crowd_) {
    crowdEffect_ = std::make_unique<engine::InstancedModelEffect>();
    clipBounds_ = std::make_unique<engine::ClipBounds>(model_.data);
    crowdCulling_.Bind(*crowd_);
  }
  world_.SetCulling(options_.culling);
  sky_ = std::make_unique<engine::SkyGradient>();
  shadow_ = std::make_unique<engine::BlobShadow>();
  shadowMap_ = std::make_unique<engine::ShadowMap>(kShadowMapSize);
  lines_ = std::make_unique<engine::DebugDraw>(4 * skeleton.BoneCount() + 96);
  text_ = std::make_unique<engine::TextOverlay>();
#ifdef WALKER_HAS_IMGUI
  if (!Device().IsHeadless()) panel_ = std::make_unique<ImGuiLayer>();
#endif
  bindPosePalette_.assign(skeleton.BoneCount(), glm::mat4(1.0f));
  world_.Load();

  // The pelvis (or the first bone) carries the blob shadow; its bind-pose height is "standing".
  pelvisBone_ = 0;
  for (const char* name : {"hips", "pelvis", "hip"}) {
    const int bone = animation_->BoneIndex(name);
    if (bone >= 0 && pelvisBone_ == 0) pelvisBone_ = bone;
  }
  if (skeleton.BoneCount() > 0) {
    const glm::mat4 bind = glm::inverse(skeleton.bonesInverseBindPose[pelvisBone_]);
    pelvisRestHeight_ = (CharacterWorld(glm::vec3(0.0f), 0.0f) * bind[3]).y;
  }
  collision_.Build(world_.Layout(), kWorldHalfSize);
  collectibles_.Reset(world_.Layout().collectibles);
  if (!posing_) BindFootIk();
  PlaceHero();
  if (!options_.tracePath.empty()) trace_.Open(options_.tracePath);
  if (!options_.recordPath.empty()) {
    // The record holds the input; where the run starts (--spawn, --model, --dt, ...) is the flags'.
    recorder_.Open(
        options_.recordPath,
        "played as: walker " + options_.commandLine +
            "\n# replay with: walker --headless --input FILE and the same --spawn, --model, "
            "--dt, --crowd and --no-ik flags");
  }
  UpdateCamera(0.0f);
}

void WalkerGame::PlaceHero() {
  // The hero's capsule: a human's shoulder radius, and the character's standing height.
  Capsule capsule;
  const engine::ModelData& data = *model_.data;
  capsule.height =
      std::max(2.0f * capsule.radius, (data.boundsMax.y - data.boundsMin.y) * modelScale_);
  if (!posing_) controller_.SetCollision(&collision_, capsule);
  const Spawn spawn = options_.spawn.value_or(Spawn{});
  glm::vec3 asked(spawn.x, 0.0f, spawn.z);
  glm::vec3 start = asked;
  if (!posing_) {
    // Dropped from 2 m onto whatever is below the spot: the ground, a step, the landing, a crate's
    // top. Taller props (pillars, trees) are not stood on: a spot inside them is moved out.
    constexpr float kDrop = 2.0f;
    asked.y =
        collision_.GroundBelow(glm::vec3(spawn.x, kDrop, spawn.z), kDrop, capsule.radius).height;
    start = collision_.NearestFree(asked, capsule);
  }
  if (start != asked) {
    std::fprintf(
        stderr,
        "walker: warning: --spawn %.2f,%.2f is inside a collider or past the world's edge; "
        "starting at the nearest free point %.2f,%.2f\n",
        asked.x, asked.z, start.x, start.z);
  }
  controller_.Teleport(start, spawn.heading);
  if (!posing_) follow_.SetCollision(&collision_);
  follow_.yaw = spawn.heading;  // the camera starts behind the hero, so W walks along the heading
  follow_.Snap(controller_.Position());
}

void WalkerGame::BindFootIk() {
  const engine::AnimatedModelData& skeleton = model_.data->skeleton;
  engine::LegSet legs;
  if (!options_.ikLegs.empty()) {
    try {
      legs = engine::LegsFromNames(skeleton, options_.ikLegs);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(model_.sourceName + ": --ik-legs: " + e.what());
    }
  } else {
    legs = engine::FindLegs(skeleton);
  }
  if (!footIk_.Bind(skeleton, legs, model_.data->boundsMin.y)) {
    std::fprintf(stderr,
                 "walker: warning: %s: no legs found by name or shape; playing without foot IK "
                 "(name them with --ik-legs THIGH,SHIN,FOOT;THIGH,SHIN,FOOT)\n",
                 model_.sourceName.c_str());
    return;
  }
  std::printf("%s: foot IK on %s%s\n", model_.sourceName.c_str(),
              engine::DescribeLegs(skeleton, legs).c_str(),
              options_.footIk ? "" : " (off: --no-ik)");
  footIk_.SetGround(&ground_);
  footIk_.SetEnabled(options_.footIk);
  // Full weight from a walk to half-way to the run; none at the run's speed.
  engine::FootIkSettings settings;
  settings.fullSpeed = tuning_.walkSpeed * 1.15f;
  settings.zeroSpeed =
      std::max(settings.fullSpeed + 0.1f, 0.5f * (tuning_.walkSpeed + tuning_.runSpeed) + 0.5f);
  footIk_.SetSettings(settings);
  footIk_.SetWorld(CharacterWorld(controller_.Position(), controller_.Heading()));
  animation_->SetPoseSolver(&footIk_);
}

void WalkerGame::UnloadContent() {
  if (!options_.statsPath.empty()) WriteStatsFile();
  trace_.Close();
  recorder_.Close(lastStepEnd_);
  world_.Unload();
  text_.reset();
#ifdef WALKER_HAS_IMGUI
  panel_.reset();
#endif
  lines_.reset();
  shadow_.reset();
  shadowMap_.reset();
  sky_.reset();
  gpuModel_.reset();
  crowdEffect_.reset();
  animatedEffect_.reset();
  staticEffect_.reset();
  glfwInput_.reset();
  engine::Game::UnloadContent();
}

void WalkerGame::HandleKeys() {
  if (input_.Pressed(engine::Key::kEscape)) Exit();
  if (input_.Pressed(engine::Key::kP)) paused_ = !paused_;
  if (input_.Pressed(engine::Key::kF1)) showHelp_ = !showHelp_;
  if (input_.Pressed(engine::Key::kF12)) screenshotRequested_ = true;
  if (!posing_ && input_.Pressed(engine::Key::kR)) {
    // A new round: every gem back, the clock at zero, the hero at the start.
    collectibles_.Restart();
    PlaceHero();
  }
  teaching_.HandleKeys(input_, &paused_);
  static_assert(kDebugViewCount == 6, "one number key per debug view");
  const engine::Key viewKeys[kDebugViewCount - 1] = {
      engine::Key::k1, engine::Key::k2, engine::Key::k3, engine::Key::k4, engine::Key::k5};
  for (int i = 0; i < kDebugViewCount - 1; ++i) {
    if (!input_.Pressed(viewKeys[i])) continue;
    const DebugView view = static_cast<DebugView>(i + 1);
    debugView_ = debugView_ == view ? DebugView::kNone : view;
  }
  // The clip browser: C steps through every clip, then back to gameplay; -/= set its speed.
  if (!posing_ && input_.Pressed(engine::Key::kC) && animation_->ClipCount() > 0) {
    StartBrowsing(browsedClip_ + 1 < animation_->ClipCount() ? browsedClip_ + 1 : -1);
  }
  if (input_.Pressed(engine::Key::kMinus)) browseSpeed_ = std::max(0.125f, browseSpeed_ * 0.5f);
  if (input_.Pressed(engine::Key::kEqual)) browseSpeed_ = std::min(4.0f, browseSpeed_ * 2.0f);
  const int bones = static_cast<int>(animation_->BoneCount());
  if (debugView_ == DebugView::kWeights && bones > 0) {
    if (input_.Pressed(engine::Key::kE)) debugBone_ = (debugBone_ + 1) % bones;
    if (input_.Pressed(engine::Key::kQ)) debugBone_ = (debugBone_ + bones - 1) % bones;
  }
}

void WalkerGame::UpdateCamera(float dt) {
  if (Device().Height() > 0)
    camera_.aspect = static_cast<float>(Device().Width()) / Device().Height();
  if (posing_) {
    // Frame the bind-pose bounds, placed in the world, from the front and a little to the side.
    const engine::ModelData& data = *model_.data;
    const glm::mat4 world = CharacterWorld(controller_.Position(), controller_.Heading());
    glm::vec3 corners[8];
    for (int i = 0; i < 8; ++i) {
      const glm::vec3 corner((i & 1) ? data.boundsMax.x : data.boundsMin.x,
                             (i & 2) ? data.boundsMax.y : data.boundsMin.y,
                             (i & 4) ? data.boundsMax.z : data.boundsMin.z);
      corners[i] = glm::vec3(world * glm::vec4(corner, 1.0f));
    }
    engine::FrameBounds(engine::BoundsOf(corners, 8), glm::vec3(-0.45f, -0.25f, -1.0f), &camera_);
    camera_.farPlane = std::max(camera_.farPlane, 300.0f);  // keep the ground to the horizon
    return;
  }
  follow_.Update(controller_.Position(), dt);
  follow_.Apply(camera_);
}

void WalkerGame::Update(const engine::GameTime& realTime) {
  // Scripted keys are applied at the step's start time: W:0-2 holds W for exactly 2 s of steps;
  // a range inside the step is a tap.
  if (!script_.Empty()) script_.Apply(realTime.total - realTime.elapsed, realTime.total, input_);
  if (glfwInput_) glfwInput_->PollGamepad();
  HandleKeys();
  // The teaching view's slow motion scales the simulated step; the script keeps real game time.
  engine::GameTime time = realTime;
  time.elapsed *= teaching_.TimeScale();
  const float dt = static_cast<float>(time.elapsed);

  const engine::GamepadState& pad = input_.Gamepad();
  bool panelHasMouse = false;
#ifdef WALKER_HAS_IMGUI
  panelHasMouse = panel_ && panel_->WantsMouse();
#endif
  // Recorded as this step consumes it: every source has written, nothing has been retired.
  recorder_.Record(realTime.total - realTime.elapsed, realTime.total, input_, !panelHasMouse);
  lastStepEnd_ = realTime.total;
  if (!panelHasMouse && (input_.MouseDown(0) || input_.MouseDown(1))) {
    follow_.Orbit(-input_.MouseDelta().x * 0.006f, input_.MouseDelta().y * 0.005f);
  }
  follow_.Orbit(-pad.rightStick.x * 2.4f * dt, -pad.rightStick.y * 1.6f * dt);
  if (debugView_ != DebugView::kWeights) {
    const float keyOrbit =
        (input_.Down(engine::Key::kE) ? 1.0f : 0.0f) - (input_.Down(engine::Key::kQ) ? 1.0f : 0.0f);
    follow_.Orbit(keyOrbit * 1.8f * dt, 0.0f);
  }
  if (!panelHasMouse) follow_.Zoom(input_.Wheel());

  const bool singleStep = teaching_.TakeStep();
  if (!paused_ || singleStep) {
    if (!posing_) {
      using engine::Key;
      MoveIntent intent;
      intent.move.x = (input_.Down(Key::kD) || input_.Down(Key::kRight) ? 1.0f : 0.0f) -
                      (input_.Down(Key::kA) || input_.Down(Key::kLeft) ? 1.0f : 0.0f);
      intent.move.y = (input_.Down(Key::kW) || input_.Down(Key::kUp) ? 1.0f : 0.0f) -
                      (input_.Down(Key::kS) || input_.Down(Key::kDown) ? 1.0f : 0.0f);
      intent.move += pad.leftStick;
      intent.run = input_.Down(Key::kShift) || pad.run;
      intent.cameraYaw = follow_.yaw;
      if (browsedClip_ >= 0) {
        // Browsing clips in place: the character stands still and plays the chosen clip.
        controller_.Update(MoveIntent{glm::vec2(0.0f), false, follow_.yaw}, tuning_, dt);
        animation_->SetSpeed(browseSpeed_);
      } else {
        intent.jump = input_.Pressed(Key::kSpace) || (pad.action && !gamepadActionHeld_);
        controller_.Update(intent, tuning_, dt);
        locomotion_.Update(controller_.Speed(), controller_.Phase(),
                           controller_.PhaseLength(tuning_), input_.Pressed(Key::kG));
        collectibles_.Update(controller_.Position(), controller_.CollisionCapsule(), dt);
      }
    }
    gamepadActionHeld_ = pad.action;
    // Foot IK runs inside the hero's update below, placed where the controller left it.
    footIk_.SetWorld(CharacterWorld(controller_.Position(), controller_.Heading()));
    footIk_.Advance(controller_.Speed(), controller_.Grounded(), dt);
    // The cool light circles the scene once every 14 seconds of game time.
    const float angle = static_cast<float>(time.total) * (2.0f * kPi / 14.0f);
    lights_.lights[1].position =
        controller_.Position() + glm::vec3(7.0f * std::cos(angle), 3.5f, 7.0f * std::sin(angle));
    engine::Game::Update(time);
    if (crowd_) {
      const auto start = std::chrono::steady_clock::now();
      crowd_->Update(dt, crowdWorkers_.get());
      crowdUpdateTimes_.Record(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count());
    }
  }
  teaching_.Update(*animation_);
  UpdateCamera(dt);
  if (trace_.IsOpen()) {
    trace_.Record(UpdateCount() + 1, realTime.total, controller_.Position(), controller_.Heading(),
                  controller_.Grounded());
  }
  input_.EndStep();
}

engine::Camera WalkerGame::LightCamera() const {
  engine::Camera light;
  light.position = lights_.lights[0].position;
  light.target = controller_.Position();
  light.fovY = glm::radians(80.0f);  // about 11 m around the character at the key light's distance
  light.aspect = 1.0f;
  light.nearPlane = 2.0f;
  light.farPlane = 60.0f;
  return light;
}

void WalkerGame::StageCharacterPalettes() {
  engine::AnimatedModelEffect& effect = *animatedEffect_;
  const bool bindPose = debugView_ == DebugView::kBindPose;
  const auto stage = [&](const engine::AnimatedModel& model) {
    return bindPose ? effect.StagePalette(bindPosePalette_.data(), bindPosePalette_.size())
                    : effect.StagePalette(engine::RowsOf(model.AffinePalette().data()),
                                          model.BoneCount());
  };
  effect.BeginPalettes();
  heroPalette_ = stage(*animation_);
  if (teaching_.Active()) snappedPalette_ = stage(teaching_.Snapped());
  effect.UploadPalettes();
}

void WalkerGame::DrawCharacters(const engine::Camera& camera, bool shadowPass) {
  DrawCharacter(heroPalette_, CharacterWorld(controller_.Position(), controller_.Heading()),
                camera);
  if (crowd_ && crowdCulling_.Count() > 0) {
    // One instanced draw per part and level for the pass's ranges; the palettes went up once.
    crowdEffect_->SetView(camera.View());
    crowdEffect_->SetProjection(camera.Projection());
    crowdEffect_->Apply();
    crowdEffect_->SetLights(lights_, camera.position);
    for (int lod = 0; lod < engine::kLodLevels; ++lod) {
      const size_t first =
          shadowPass ? crowdCulling_.ShadowFirst(lod) : crowdCulling_.ViewFirst(lod);
      const size_t count =
          shadowPass ? crowdCulling_.ShadowCount(lod) : crowdCulling_.ViewCount(lod);
      if (count > 0) crowdEffect_->Draw(*gpuModel_, first, count, lod);
    }
  }
  if (teaching_.Active()) {
    const glm::mat4 world = CharacterWorld(controller_.Position(), controller_.Heading());
    DrawCharacter(snappedPalette_, teaching_.SnappedWorld(world), camera);
  }
}

void WalkerGame::DrawCharacter(int paletteBase, const glm::mat4& world,
                               const engine::Camera& camera) {
  engine::AnimatedModelEffect& effect = *animatedEffect_;
  effect.SetView(camera.View());
  effect.SetProjection(camera.Projection());
  effect.SetWorld(world);
  effect.SetDebugBone(debugView_ == DebugView::kWeights ? debugBone_ : -1);
  effect.SetLights(lights_, camera.position);
  effect.UsePalette(paletteBase);
  gpuModel_->Draw(effect);
}

void WalkerGame::DrawFootIk() {
  if (!footIk_.Bound()) return;
  const glm::vec4 ray(1.0f, 0.85f, 0.2f, 1.0f), miss(0.6f, 0.6f, 0.6f, 1.0f);
  const glm::vec4 target(1.0f, 0.25f, 0.2f, 1.0f), plane(0.2f, 0.9f, 1.0f, 1.0f);
  const glm::vec4 sole(0.3f, 1.0f, 0.4f, 1.0f);
  for (int leg = 0; leg < 2; ++leg) {
    const engine::FootState& foot = footIk_.Foot(leg);
    // The knee plane: hip, knee and ankle as a triangle; the ray over it, beside the shin.
    lines_->Line(foot.hip, foot.knee, plane);
    lines_->Line(foot.knee, foot.ankle, plane);
    lines_->Line(foot.ankle, foot.hip, plane);
    lines_->Line(foot.rayStart, foot.rayEnd, foot.hit ? ray : miss);
    if (foot.hit) lines_->Line(foot.rayEnd, foot.rayEnd + 0.15f * foot.normal, ray);
    const float size = 0.04f;
    for (int axis = 0; axis < 3; ++axis) {
      glm::vec3 offset(0.0f);
      offset[axis] = size;
      lines_->Line(foot.target - offset, foot.target + offset, target);
    }
    lines_->Point(foot.target, target);
    lines_->Point(foot.sole, sole);
  }
  lines_->Flush(camera_.Projection() * camera_.View(), 9.0f, 3.0f);
}

void WalkerGame::DrawSkeleton(const engine::AnimatedModel& model, const glm::mat4& world) {
  const engine::AnimatedModelData& skeleton = model_.data->skeleton;
  lines_->Skeleton(model.BonesAbsolute().data(), skeleton.bonesParent.data(), skeleton.BoneCount(),
                   world, glm::vec4(1.0f, 0.9f, 0.2f, 1.0f), glm::vec4(0.2f, 0.9f, 1.0f, 1.0f));
  if (debugView_ == DebugView::kWeights && debugBone_ < static_cast<int>(skeleton.BoneCount())) {
    lines_->Point(glm::vec3(world * model.BoneAbsolute(debugBone_)[3]),
                  glm::vec4(1.0f, 0.2f, 0.2f, 1.0f));
  }
  lines_->Flush(camera_.Projection() * camera_.View(), 9.0f, 4.0f);
}

void WalkerGame::DrawStatusText() {
  const engine::AnimatedModelData& skeleton = model_.data->skeleton;
  const glm::vec4 white(1.0f);
  ClipWeight active[3];
  const int activeCount = ActiveClips(*animation_, active);
  int written = std::snprintf(textBuffer_, sizeof(textBuffer_),
                              "%s   %s   %.2f m/s   view: %s%s\n"
                              "frame %.2f ms   update %.3f ms\n",
                              model_.sourceName.c_str(), ModeName(), controller_.Speed(),
                              Info(debugView_).label, paused_ ? "   PAUSED" : "",
                              FrameTimes().Last(), UpdateTimes().Last());
  for (int i = 0; i < activeCount && written > 0 && written < static_cast<int>(sizeof(textBuffer_));
       ++i) {
    written += std::snprintf(textBuffer_ + written, sizeof(textBuffer_) - written,
                             "clip %-16s weight %.2f\n",
                             skeleton.animations[active[i].clip].name.c_str(), active[i].weight);
  }
  if (browsedClip_ >= 0 && written > 0 && written < static_cast<int>(sizeof(textBuffer_))) {
    written += std::snprintf(textBuffer_ + written, sizeof(textBuffer_) - written,
                             "browsing clip %d/%d at x%.3g (C next, -/= speed)\n", browsedClip_ + 1,
                             animation_->ClipCount(), browseSpeed_);
  }
  if (debugView_ == DebugView::kWeights && written > 0 &&
      written < static_cast<int>(sizeof(textBuffer_)) &&
      debugBone_ < static_cast<int>(skeleton.BoneCount())) {
    std::snprintf(textBuffer_ + written, sizeof(textBuffer_) - written,
                  "heatmap bone %d: %s (Q/E to change)\n", debugBone_,
                  skeleton.boneNames[debugBone_].c_str());
  }
  text_->Panel(
      8, 8, 560,
      16 + 24.0f * (2 + activeCount + (debugView_ == DebugView::kWeights) + (browsedClip_ >= 0)),
      glm::vec4(0.05f, 0.07f, 0.1f, 0.55f));
  text_->Print(18, 16, textBuffer_, white);
}

void WalkerGame::DrawOverlay() {
  auto& device = Device();
  text_->Clear();
  const glm::vec4 dim(0.85f, 0.9f, 1.0f, 0.9f);

  // Status panel, top left, when there is no ImGui panel to show the same and more. It carries
  // timings, so headless frames (reproducible screenshots) leave it out even with the help open.
  bool textStatus = !device.IsHeadless();
#ifdef WALKER_HAS_IMGUI
  textStatus = textStatus && !panel_;
#endif
  if (textStatus) DrawStatusText();

  if (showHelp_) {
    constexpr float kLine = 25.0f, kKeyColumn = 200.0f, kWidth = 660.0f;
    size_t lineCount = 0;
    const HelpLine* help = HelpLines(&lineCount);
    const int lines = static_cast<int>(lineCount);
    const float height = lines * kLine + 70.0f;
    // Top right, clear of the status panel on a 1280-pixel-wide window.
    const float x = std::max(8.0f, device.Width() - kWidth - 16.0f), y = 16.0f;
    text_->Panel(x, y, kWidth, height, glm::vec4(0.04f, 0.05f, 0.08f, 0.78f));
    text_->Print(x + 24, y + 16, "walker - controls", glm::vec4(1.0f, 0.85f, 0.5f, 1.0f));
    for (int i = 0; i < lines; ++i) {
      const float lineY = y + 54 + i * kLine;
      text_->Print(x + 24, lineY, help[i].keys, glm::vec4(0.6f, 0.85f, 1.0f, 1.0f));
      text_->Print(x + 24 + kKeyColumn, lineY, help[i].action, dim);
    }
  } else {
    text_->Print(18, device.Height() - 30.0f, "F1 help", dim);
  }
  text_->Draw(device.Width(), device.Height());
}

void WalkerGame::DrawGemCounter() {
  auto& device = Device();
  if (collectibles_.Count() == 0) return;
  if (collectibles_.Finished()) {
    std::snprintf(gemText_, sizeof(gemText_), "all %d gems in %.1f s - R plays again",
                  collectibles_.Count(), collectibles_.Elapsed());
  } else {
    std::snprintf(gemText_, sizeof(gemText_), "gems %d/%d   %.1f s", collectibles_.Collected(),
                  collectibles_.Count(), collectibles_.Elapsed());
  }
  // Half size on small frames, so the line never covers the top of the view.
  const float scale = device.Height() < 400 ? 1.0f : 2.0f;
  const float pad = 7.0f * scale, width = engine::TextOverlay::TextWidth(gemText_, scale) + 2 * pad;
  const float x = 0.5f * (device.Width() - width), y = 4.0f * scale;
  text_->Clear();
  text_->Panel(x, y, width, 7.0f * scale + 2 * pad, glm::vec4(0.05f, 0.07f, 0.1f, 0.6f));
  text_->Print(x + pad, y + pad, gemText_, glm::vec4(1.0f, 0.85f, 0.35f, 1.0f), scale);
  text_->Draw(device.Width(), device.Height());
}

void WalkerGame::StartBrowsing(int clip) {
  if (posing_ || clip == browsedClip_) return;
  browsedClip_ = clip;
  if (clip >= 0) {
    animation_->ClearLayer();
    animation_->CrossFade(clip, 0.2f, true);
  } else {
    locomotion_.Resume();
  }
}

const char* WalkerGame::ModeName() const {
  if (posing_) return "pose";
  if (browsedClip_ >= 0) return "browse";
  return GaitName(locomotion_.CurrentGait());
}

void WalkerGame::UpdateTitle() {
  GLFWwindow* window = Device().Window();
  if (!window) return;
  // A few times a second is plenty, and keeps the title readable.
  if (++framesSinceTitle_ < 15) return;
  framesSinceTitle_ = 0;
  std::snprintf(titleBuffer_, sizeof(titleBuffer_), "walker - %s - frame %.2f ms, update %.3f ms%s",
                model_.sourceName.c_str(), FrameTimes().Last(), UpdateTimes().Last(),
                paused_ ? " - paused" : "");
  glfwSetWindowTitle(window, titleBuffer_);
}

void WalkerGame::Draw(const engine::GameTime& time) {
  auto& device = Device();
  if (device.Width() == 0 || device.Height() == 0) return;  // minimised
  camera_.aspect = static_cast<float>(device.Width()) / device.Height();
  const glm::mat4 view = camera_.View(), projection = camera_.Projection();
  const glm::mat4 viewProjection = projection * view;

  // Shadow pass: props and characters seen from the key light, depth only. Both faces cast, so
  // open meshes and thin props still block the light.
  const engine::Camera lightCamera = LightCamera();
  const glm::mat4 lightViewProjection = lightCamera.Projection() * lightCamera.View();
  if (crowd_) {
    const LodView lodView{camera_.position,
                          device.Height() / (2.0f * std::tan(0.5f * camera_.fovY))};
    crowdCulling_.Partition(*crowd_, *clipBounds_, engine::Frustum(lightViewProjection),
                            engine::Frustum(viewProjection), lodView, options_.culling,
                            options_.levelsOfDetail);
    crowdEffect_->SetInstances(engine::RowsOf(crowdCulling_.Palettes()), crowd_->BoneCount(),
                               crowdCulling_.Worlds(), crowdCulling_.Count());
    drawCounts_.crowdShadow = crowdCulling_.ShadowTotal();
    drawCounts_.crowdMain = crowdCulling_.ViewTotal();
    for (int lod = 0; lod < engine::kLodLevels; ++lod) {
      drawCounts_.crowdMainPerLod[lod] = crowdCulling_.ViewCount(lod);
    }
  }
  // Each character's palette goes up once per frame; every pass then only picks its base.
  StageCharacterPalettes();
  shadowMap_->Begin();
  glDisable(GL_CULL_FACE);
  drawCounts_.propsShadow = world_.DrawProps(*staticEffect_, lightCamera, lights_);
  DrawCharacters(lightCamera, true);
  shadowMap_->End();
  device.BeginFrame();  // back to the frame's own target and viewport

  glClearColor(0.7f, 0.8f, 0.9f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  const bool wireframe = debugView_ == DebugView::kWireframe;
  // Occluders before what they hide: the depth test then rejects hidden ground and sky pixels
  // before they are shaded, which is most of a software renderer's frame. Props come first, the
  // costly ground next, and the sky last, at the far plane, fills only what is left.
  if (wireframe) glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  drawCounts_.propsMain = world_.DrawProps(*staticEffect_, camera_, lights_);
  if (!posing_)
    world_.DrawGems(*staticEffect_, camera_, lights_, collectibles_,
                    static_cast<float>(time.total));
  world_.DrawGround(camera_, lights_, *shadowMap_, lightViewProjection);
  if (wireframe) glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

  // Soft contact shadows under everything, also beyond the shadow map's reach.
  for (const World::ShadowSpot& spot : world_.ShadowSpots()) {
    shadow_->Draw(viewProjection, spot.center, glm::vec2(spot.radius), 0.2f);
  }
  const float footprint =
      0.26f * (model_.data->boundsMax.y - model_.data->boundsMin.y) * modelScale_;
  const glm::mat4 world = CharacterWorld(controller_.Position(), controller_.Heading());
  // The shadow follows the pelvis: it sways with the body, lies on the surface below it (a step,
  // a crate's top), and shrinks and fades as a jump lifts it.
  const glm::vec3 pelvis(world * animation_->BoneAbsolute(pelvisBone_)[3]);
  const GroundHit below = collision_.GroundBelow(pelvis, pelvis.y + 1.0f);
  const float groundHeight = below.hit ? below.height : 0.0f;
  const float lift = std::max(0.0f, pelvis.y - groundHeight - pelvisRestHeight_);
  const float shrink = 1.0f / (1.0f + 1.5f * lift);
  shadow_->Draw(viewProjection, pelvis, glm::vec2(footprint, footprint * 1.1f) * shrink,
                0.4f * shrink, groundHeight);
  for (size_t i = 0; i < crowdPositions_.size(); ++i) {
    if (!crowdCulling_.InView(i)) continue;
    shadow_->Draw(viewProjection, crowdPositions_[i], glm::vec2(footprint), 0.5f);
  }

  // Open meshes and mirrored parts are common in downloaded characters: draw both faces.
  glDisable(GL_CULL_FACE);
  if (wireframe) glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  DrawCharacters(camera_, false);
  if (wireframe) glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glEnable(GL_CULL_FACE);
  sky_->Draw(view, projection);
  if (debugView_ == DebugView::kSkeleton || debugView_ == DebugView::kWeights) {
    DrawSkeleton(*animation_, world);
  }
  if (debugView_ == DebugView::kFootIk) DrawFootIk();

  // Headless frames (tests, screenshots) must be reproducible, so the panel with its timings is
  // left out there; the help overlay still shows when a script presses F1.
  if (!device.IsHeadless() || showHelp_) DrawOverlay();
  if (!posing_) DrawGemCounter();
  if (debugView_ == DebugView::kWeights) {
    // The heatmap's colour key, bottom right, clear of the other panels; no timings, so headless
    // frames show it too.
    const float barHeight = std::min(200.0f, 0.35f * device.Height());
    text_->Clear();
    engine::AddHeatmapKey(*text_, device.Width() - 30.0f, device.Height() - barHeight - 16.0f,
                          16.0f, barHeight);
    text_->Draw(device.Width(), device.Height());
  }
  if (teaching_.Active() && !showHelp_) {
    // No timings in this panel, so it is drawn headless too and screenshots stay reproducible.
    // Both it and the help want the top right; the help wins until F1 closes it.
    text_->Clear();
    teaching_.AddText(*text_, device.Width(), device.Height(), camera_, world);
    text_->Draw(device.Width(), device.Height());
  }
#ifdef WALKER_HAS_IMGUI
  if (panel_) {
    panel_->BeginFrame(device.Width(), device.Height(),
                       static_cast<float>(FrameTimes().Last() / 1000.0), input_);
    BuildPanel();
    panel_->Render();
  }
#endif
  input_.EndFrame();
  engine::Game::Draw(time);

  if (screenshotRequested_) {
    screenshotRequested_ = false;
    // Never overwrite an earlier screenshot, from this run or an earlier one.
    char name[64];
    do {
      std::snprintf(name, sizeof(name), "walker_%03d.png", ++screenshotCount_);
    } while (std::filesystem::exists(name));
    engine::SavePng(device.ReadPixels(), name);
    std::printf("wrote %s\n", name);
  }
  UpdateTitle();
}

void WalkerGame::WriteStatsFile() {
  StatsReport report;
  report.model = model_.sourceName;
  report.position = controller_.Position();
  report.headingRadians = controller_.Heading();
  report.speed = controller_.Speed();
  report.walkSpeed = tuning_.walkSpeed;
  report.runSpeed = tuning_.runSpeed;
  report.gait = ModeName();
  if (animation_) {
    ClipWeight active[3];
    const int count = ActiveClips(*animation_, active);
    for (int i = 0; i < count; ++i) {
      report.clips.emplace_back(model_.data->skeleton.animations[active[i].clip].name,
                                active[i].weight);
    }
  }
  report.frameMs = FrameTimes().Summary();
  report.updateMs = UpdateTimes().Summary();
  report.updates = UpdateCount();
  if (crowd_) {
    report.crowd = static_cast<int>(crowd_->Count());
    report.crowdThreads = crowdWorkers_->ThreadCount();
    report.crowdUpdateMs = crowdUpdateTimes_.Summary();
  }
  report.gameTime = Time().total;
  report.grounded = controller_.Grounded();
  report.footIk = footIk_.Bound() && options_.footIk;
  report.footIkWeight = footIk_.Weight();
  if (footIk_.Bound()) {
    report.legs = engine::DescribeLegs(model_.data->skeleton, footIk_.Legs());
    for (int leg = 0; leg < 2; ++leg) {
      report.feet.push_back({footIk_.Foot(leg).sole, footIk_.Foot(leg).ground});
    }
  }
  report.maxPenetration = controller_.MaxPenetration();
  report.collected = collectibles_.Collected();
  report.collectibles = collectibles_.Count();
  report.capsuleRadius = controller_.CollisionCapsule().radius;
  report.capsuleHeight = controller_.CollisionCapsule().height;
  report.renderer = Device().Renderer();
  report.backend = engine::BackendName(Device().GetBackend());
  report.softwareRenderer = Device().IsSoftwareRenderer();
  report.msaaSamples = Device().Samples();
  report.culling = options_.culling;
  report.levelsOfDetail = options_.levelsOfDetail;
  for (int lod = 0; lod < engine::kLodLevels; ++lod) {
    report.crowdMainPerLod.push_back(drawCounts_.crowdMainPerLod[lod]);
    if (gpuModel_) report.trianglesPerLod.push_back(gpuModel_->TrianglesAtLod(lod));
  }
  report.crowdDrawnShadow = drawCounts_.crowdShadow;
  report.crowdDrawnMain = drawCounts_.crowdMain;
  report.propsDrawnShadow = drawCounts_.propsShadow;
  report.propsDrawnMain = drawCounts_.propsMain;
  report.propCount = world_.PropCount();
  WriteStats(report, options_.statsPath);
  std::printf("wrote %s\n", options_.statsPath.c_str());
}

#ifdef WALKER_HAS_IMGUI
void WalkerGame::BuildPanel() {
  const engine::AnimatedModelData& skeleton = model_.data->skeleton;
  ImGui::SetNextWindowPos(ImVec2(10.0f, 10.0f), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(390.0f, 0.0f), ImGuiCond_FirstUseEver);
  ImGui::Begin("walker");
  ImGui::Text("%s: %zu bones, %zu clips", model_.sourceName.c_str(), skeleton.BoneCount(),
              skeleton.animations.size());
  ImGui::Text("frame %.2f ms   update %.3f ms", FrameTimes().Last(), UpdateTimes().Last());
  ImGui::Text("%s   %.2f m/s   heading %.0f deg", ModeName(), controller_.Speed(),
              glm::degrees(controller_.Heading()));
  ImGui::Checkbox("pause (P)", &paused_);

  if (ImGui::CollapsingHeader("Clips", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::TextDisabled("click a clip to play it in place (C)");
    for (int i = 0; i < static_cast<int>(skeleton.animations.size()); ++i) {
      ImGui::PushID(i);
      if (ImGui::Selectable(skeleton.animations[i].name.c_str(), browsedClip_ == i, 0,
                            ImVec2(200.0f, 0.0f))) {
        StartBrowsing(browsedClip_ == i ? -1 : i);
      }
      ImGui::SameLine(220.0f);
      ImGui::Text("%.2f s", skeleton.animations[i].duration);
      ImGui::PopID();
    }
    if (ImGui::Button("back to play")) StartBrowsing(-1);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(170.0f);
    ImGui::SliderFloat("speed", &browseSpeed_, 0.125f, 4.0f, "%.2fx");
    ImGui::Separator();
    ClipWeight active[3];
    const int count = ActiveClips(*animation_, active);
    for (int i = 0; i < count; ++i) {
      ImGui::ProgressBar(active[i].weight, ImVec2(200.0f, 0.0f),
                         skeleton.animations[active[i].clip].name.c_str());
      ImGui::SameLine();
      ImGui::Text(i == 0 ? "current"
                         : (animation_->LayerClip() == active[i].clip ? "layer" : "fading out"));
    }
  }

  if (ImGui::CollapsingHeader("Debug views", ImGuiTreeNodeFlags_DefaultOpen)) {
    int view = static_cast<int>(debugView_);
    for (int i = 0; i < kDebugViewCount; ++i) {
      if (i % 3 != 0) ImGui::SameLine();
      char label[48];
      std::snprintf(label, sizeof(label), "%s%s%s", kDebugViews[i].key,
                    *kDebugViews[i].key ? " " : "", kDebugViews[i].label);
      ImGui::RadioButton(label, &view, i);
    }
    debugView_ = static_cast<DebugView>(view);
    const char* current = debugBone_ < static_cast<int>(skeleton.BoneCount())
                              ? skeleton.boneNames[debugBone_].c_str()
                              : "";
    if (ImGui::BeginCombo("heatmap bone", current)) {
      for (int i = 0; i < static_cast<int>(skeleton.BoneCount()); ++i) {
        if (ImGui::Selectable(skeleton.boneNames[i].c_str(), debugBone_ == i)) {
          debugBone_ = i;
          debugView_ = DebugView::kWeights;
        }
      }
      ImGui::EndCombo();
    }
  }
  ImGui::End();
}
#else
void WalkerGame::BuildPanel() {}
#endif

}  // namespace walker
