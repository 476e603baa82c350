#include "game/walker_game.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "engine/content/image.h"
#include "engine/graphics/model_framing.h"
#include "game/stats_report.h"

namespace walker {

WalkerGame::WalkerGame(const Options& options)
    : engine::Game(options.game), options_(options), content_(DefaultContentDirectory()) {
  // Components and the game's own loading find the content through the service, as in XNA.
  Services().Add<engine::ContentManager>(&content_);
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

void WalkerGame::LoadContent() {
  engine::Game::LoadContent();
  rig_.Load(options_, Services().Get<engine::ContentManager>(),
            AddComponent<engine::AnimatedModel>());
  teaching_.Load(rig_.Model().data);
  crowd_.Load(rig_, options_.crowd, options_.culling, options_.levelsOfDetail);

  // The debug view and heatmap bone asked for on the command line, resolved once here.
  choices_.view = options_.debugView;
  if (!options_.debugBone.empty()) {
    choices_.debugBone = rig_.Animation().BoneIndex(options_.debugBone);
    if (choices_.debugBone < 0) {
      throw std::runtime_error(rig_.Model().sourceName + ": no bone named '" + options_.debugBone +
                               "'");
    }
  }

  scene_.Load(rig_, controller_, teaching_, crowd_, world_, collision_, collectibles_,
              options_.crowd > 0 && options_.levelsOfDetail);
  world_.SetCulling(options_.culling);
  overlay_.Load(rig_, controller_, teaching_, collectibles_, !Device().IsHeadless());
  world_.Load();

  collision_.Build(world_.Layout(), kWorldHalfSize);
  collectibles_.Reset(world_.Layout().collectibles);
  if (!rig_.Posing()) rig_.BindFootIk(options_, &ground_, HeroWorld());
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
  capsule.height = std::max(2.0f * capsule.radius, rig_.Height());
  const bool posing = rig_.Posing();
  if (!posing) controller_.SetCollision(&collision_, capsule);
  const Spawn spawn = options_.spawn.value_or(Spawn{});
  glm::vec3 asked(spawn.x, 0.0f, spawn.z);
  glm::vec3 start = asked;
  if (!posing) {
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
  if (!posing) follow_.SetCollision(&collision_);
  follow_.yaw = spawn.heading;  // the camera starts behind the hero, so W walks along the heading
  follow_.Snap(controller_.Position());
}

void WalkerGame::UnloadContent() {
  if (!options_.statsPath.empty()) WriteStatsFile();
  trace_.Close();
  recorder_.Close(lastStepEnd_);
  world_.Unload();
  overlay_.Unload();
  scene_.Unload();
  glfwInput_.reset();
  engine::Game::UnloadContent();
}

void WalkerGame::HandleKeys() {
  if (input_.Pressed(engine::Key::kEscape)) Exit();
  if (input_.Pressed(engine::Key::kP)) choices_.paused = !choices_.paused;
  if (input_.Pressed(engine::Key::kF1)) choices_.showHelp = !choices_.showHelp;
  if (input_.Pressed(engine::Key::kF12)) screenshotRequested_ = true;
  if (!rig_.Posing() && input_.Pressed(engine::Key::kR)) {
    // A new round: every gem back, the clock at zero, the hero at the start.
    collectibles_.Restart();
    PlaceHero();
  }
  teaching_.HandleKeys(input_, &choices_.paused);
  HandleViewKeys();
  // The clip browser: C steps through every clip, then back to gameplay; -/= set its speed.
  const int clips = rig_.Animation().ClipCount();
  if (!rig_.Posing() && input_.Pressed(engine::Key::kC) && clips > 0) {
    rig_.Browse(rig_.BrowsedClip() + 1 < clips ? rig_.BrowsedClip() + 1 : -1);
  }
  if (input_.Pressed(engine::Key::kMinus)) {
    rig_.SetBrowseSpeed(std::max(0.125f, rig_.BrowseSpeed() * 0.5f));
  }
  if (input_.Pressed(engine::Key::kEqual)) {
    rig_.SetBrowseSpeed(std::min(4.0f, rig_.BrowseSpeed() * 2.0f));
  }
}

void WalkerGame::HandleViewKeys() {
  static_assert(kDebugViewCount == 6, "one number key per debug view");
  const engine::Key viewKeys[kDebugViewCount - 1] = {
      engine::Key::k1, engine::Key::k2, engine::Key::k3, engine::Key::k4, engine::Key::k5};
  for (int i = 0; i < kDebugViewCount - 1; ++i) {
    if (!input_.Pressed(viewKeys[i])) continue;
    const DebugView view = static_cast<DebugView>(i + 1);
    choices_.view = choices_.view == view ? DebugView::kNone : view;
  }
  const int bones = static_cast<int>(rig_.Animation().BoneCount());
  if (choices_.view == DebugView::kWeights && bones > 0) {
    if (input_.Pressed(engine::Key::kE)) choices_.debugBone = (choices_.debugBone + 1) % bones;
    if (input_.Pressed(engine::Key::kQ)) {
      choices_.debugBone = (choices_.debugBone + bones - 1) % bones;
    }
  }
}

void WalkerGame::UpdateCamera(float dt) {
  if (Device().Height() > 0)
    camera_.aspect = static_cast<float>(Device().Width()) / Device().Height();
  if (rig_.Posing()) {
    // Frame the bind-pose bounds, placed in the world, from the front and a little to the side.
    const engine::ModelData& data = rig_.Data();
    const glm::mat4 world = HeroWorld();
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

void WalkerGame::OrbitCamera(float dt, bool panelHasMouse) {
  const engine::GamepadState& pad = input_.Gamepad();
  if (!panelHasMouse && (input_.MouseDown(0) || input_.MouseDown(1))) {
    follow_.Orbit(-input_.MouseDelta().x * 0.006f, input_.MouseDelta().y * 0.005f);
  }
  follow_.Orbit(-pad.rightStick.x * 2.4f * dt, -pad.rightStick.y * 1.6f * dt);
  if (choices_.view != DebugView::kWeights) {  // Q/E pick the heatmap's bone there
    const float keyOrbit =
        (input_.Down(engine::Key::kE) ? 1.0f : 0.0f) - (input_.Down(engine::Key::kQ) ? 1.0f : 0.0f);
    follow_.Orbit(keyOrbit * 1.8f * dt, 0.0f);
  }
  if (!panelHasMouse) follow_.Zoom(input_.Wheel());
}

void WalkerGame::MoveHero(float dt) {
  using engine::Key;
  const engine::GamepadState& pad = input_.Gamepad();
  const MovementTuning& tuning = rig_.Tuning();
  if (rig_.BrowsedClip() >= 0) {
    // Browsing clips in place: the character stands still and plays the chosen clip.
    controller_.Update(MoveIntent{glm::vec2(0.0f), false, follow_.yaw}, tuning, dt);
    rig_.Animation().SetSpeed(rig_.BrowseSpeed());
    return;
  }
  MoveIntent intent;
  intent.move.x = (input_.Down(Key::kD) || input_.Down(Key::kRight) ? 1.0f : 0.0f) -
                  (input_.Down(Key::kA) || input_.Down(Key::kLeft) ? 1.0f : 0.0f);
  intent.move.y = (input_.Down(Key::kW) || input_.Down(Key::kUp) ? 1.0f : 0.0f) -
                  (input_.Down(Key::kS) || input_.Down(Key::kDown) ? 1.0f : 0.0f);
  intent.move += pad.leftStick;
  intent.run = input_.Down(Key::kShift) || pad.run;
  intent.cameraYaw = follow_.yaw;
  intent.jump = input_.Pressed(Key::kSpace) || (pad.action && !gamepadActionHeld_);
  controller_.Update(intent, tuning, dt);
  rig_.Gaits().Update(controller_.Speed(), controller_.Phase(), controller_.PhaseLength(tuning),
                      input_.Pressed(Key::kG));
  collectibles_.Update(controller_.Position(), controller_.CollisionCapsule(), dt);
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

  const bool panelHasMouse = overlay_.PanelWantsMouse();
  // Recorded as this step consumes it: every source has written, nothing has been retired.
  recorder_.Record(realTime.total - realTime.elapsed, realTime.total, input_, !panelHasMouse);
  lastStepEnd_ = realTime.total;
  OrbitCamera(dt, panelHasMouse);

  const bool singleStep = teaching_.TakeStep();
  if (!choices_.paused || singleStep) {
    if (!rig_.Posing()) MoveHero(dt);
    gamepadActionHeld_ = input_.Gamepad().action;
    // Foot IK runs inside the hero's update below, placed where the controller left it.
    engine::FootIk& footIk = rig_.FootPlacement();
    footIk.SetWorld(HeroWorld());
    footIk.Advance(controller_.Speed(), controller_.Grounded(), dt);
    scene_.MoveLights(time.total);
    engine::Game::Update(time);
    crowd_.Update(dt);
  }
  teaching_.Update(rig_.Animation());
  UpdateCamera(dt);
  if (trace_.IsOpen()) {
    trace_.Record(UpdateCount() + 1, realTime.total, controller_.Position(), controller_.Heading(),
                  controller_.Grounded());
  }
  input_.EndStep();
}

void WalkerGame::Draw(const engine::GameTime& time) {
  auto& device = Device();
  if (device.Width() == 0 || device.Height() == 0) return;  // minimised
  camera_.aspect = static_cast<float>(device.Width()) / device.Height();
  const SceneView view{choices_.view, choices_.debugBone, !rig_.Posing(),
                       static_cast<float>(time.total)};
  scene_.Draw(device, camera_, view);
  overlay_.Draw(device, camera_, HeroWorld(), Timings(), input_, &choices_);
  input_.EndFrame();
  engine::Game::Draw(time);
  if (screenshotRequested_) SaveScreenshot();
  overlay_.UpdateTitle(device, Timings(), choices_.paused);
}

void WalkerGame::SaveScreenshot() {
  screenshotRequested_ = false;
  // Never overwrite an earlier screenshot, from this run or an earlier one.
  char name[64];
  do {
    std::snprintf(name, sizeof(name), "walker_%03d.png", ++screenshotCount_);
  } while (std::filesystem::exists(name));
  engine::SavePng(Device().ReadPixels(), name);
  std::printf("wrote %s\n", name);
}

void WalkerGame::WriteStatsFile() {
  StatsReport report;
  report.model = rig_.Model().sourceName;
  report.position = controller_.Position();
  report.headingRadians = controller_.Heading();
  report.speed = controller_.Speed();
  report.walkSpeed = rig_.Tuning().walkSpeed;
  report.runSpeed = rig_.Tuning().runSpeed;
  report.gait = rig_.ModeName();
  if (rig_.Loaded()) {
    ClipWeight active[3];
    const int count = ActiveClips(rig_.Animation(), active);
    for (int i = 0; i < count; ++i) {
      report.clips.emplace_back(rig_.Skeleton().Animations()[active[i].clip].name,
                                active[i].weight);
    }
  }
  report.frameMs = FrameTimes().Summary();
  report.updateMs = UpdateTimes().Summary();
  report.updates = UpdateCount();
  if (!crowd_.Empty()) {
    report.crowd = static_cast<int>(crowd_.Count());
    report.crowdThreads = crowd_.ThreadCount();
    report.crowdUpdateMs = crowd_.UpdateTimes().Summary();
  }
  report.gameTime = Time().total;
  report.grounded = controller_.Grounded();
  const engine::FootIk& footIk = rig_.FootPlacement();
  report.footIk = footIk.Bound() && options_.footIk;
  report.footIkWeight = footIk.Weight();
  if (footIk.Bound()) {
    report.legs = engine::DescribeLegs(rig_.Skeleton(), footIk.Legs());
    for (int leg = 0; leg < 2; ++leg) {
      report.feet.push_back({footIk.Foot(leg).sole, footIk.Foot(leg).ground});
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
    report.crowdMainPerLod.push_back(crowd_.DrawnInView(lod));
    if (scene_.Model()) {
      report.trianglesPerLod.push_back(scene_.Model()->TrianglesAtLod(lod));
      report.backFaceCulledPartsPerLod.push_back(scene_.Model()->PartsCullingBackFacesAtLod(lod));
    }
  }
  report.crowdDrawnShadow = crowd_.DrawnInShadow();
  report.crowdDrawnMain = crowd_.DrawnInView();
  report.propsDrawnShadow = scene_.PropsDrawnInShadow();
  report.propsDrawnMain = scene_.PropsDrawnInView();
  report.propCount = world_.PropCount();
  WriteStats(report, options_.statsPath);
  std::printf("wrote %s\n", options_.statsPath.c_str());
}

}  // namespace walker
