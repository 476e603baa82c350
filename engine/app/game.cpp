#include "engine/app/game.h"

#include <chrono>
#include <cstdio>
#include <exception>

#include "engine/graphics/gl.h"
#include "engine/graphics/gl_error_check.h"

namespace engine {
namespace {

double WallSeconds() {
  using Clock = std::chrono::steady_clock;
  static const Clock::time_point start = Clock::now();
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Stable insertion sort: no allocation, O(n) when already sorted (the usual frame).
template <typename T, typename Key>
void InsertionSort(std::vector<T*>& items, Key key) {
  for (size_t i = 1; i < items.size(); ++i) {
    T* item = items[i];
    size_t j = i;
    while (j > 0 && key(items[j - 1]) > key(item)) {
      items[j] = items[j - 1];
      --j;
    }
    items[j] = item;
  }
}

}  // namespace

Game::Game(GameSettings settings) : settings_(std::move(settings)), timer_(settings_.timing) {}

Game::~Game() = default;

void Game::AddComponent(std::unique_ptr<GameComponent> component) {
  GameComponent* raw = component.get();
  owned_.push_back(std::move(component));
  updateList_.push_back(raw);
  if (raw->IsDrawable()) drawList_.push_back(static_cast<DrawableGameComponent*>(raw));
  if (initialized_) {
    raw->Initialize();
    if (raw->IsDrawable() && device_) static_cast<DrawableGameComponent*>(raw)->LoadContent();
  }
}

void Game::SortComponents() {
  InsertionSort(updateList_, [](const GameComponent* c) { return c->UpdateOrder(); });
  InsertionSort(drawList_, [](const DrawableGameComponent* c) { return c->DrawOrder(); });
}

void Game::Initialize() {
  for (GameComponent* component : updateList_) component->Initialize();
  initialized_ = true;
}

void Game::LoadContent() {
  for (DrawableGameComponent* component : drawList_) component->LoadContent();
}

void Game::UnloadContent() {
  for (DrawableGameComponent* component : drawList_) component->UnloadContent();
}

void Game::Update(const GameTime& time) {
  SortComponents();
  for (GameComponent* component : updateList_) {
    if (component->Enabled()) component->Update(time);
  }
}

void Game::Draw(const GameTime& time) {
  for (DrawableGameComponent* component : drawList_) {
    if (component->Visible()) component->Draw(time);
  }
}

void Game::Tick() {
  const double frameStart = WallSeconds();
  const double realElapsed =
      settings_.lockstep ? settings_.timing.targetElapsed : frameStart - lastClock_;
  lastClock_ = frameStart;
  int steps = timer_.Advance(realElapsed);
  if (settings_.maxUpdates >= 0 && updateCount_ + steps > settings_.maxUpdates) {
    steps = static_cast<int>(settings_.maxUpdates - updateCount_);
  }
  const double updateStart = WallSeconds();
  for (int i = 0; i < steps && !exitRequested_; ++i) {
    time_.elapsed = timer_.StepSeconds();
    time_.total += time_.elapsed;
    time_.runningSlowly = timer_.RunningSlowly();
    Update(time_);
    ++updateCount_;
  }
  if (steps > 0) updateTimes_.Record((WallSeconds() - updateStart) * 1000.0);
  if (settings_.maxUpdates >= 0 && updateCount_ >= settings_.maxUpdates) exitRequested_ = true;
  // Draw whenever something moved, and always for the final frame so a screenshot shows it.
  if (steps > 0 || exitRequested_) {
    device_->BeginFrame();
    Draw(time_);
    CheckGlErrors("Draw");  // one branch in release builds; throws in debug builds and tests
    if (exitRequested_) OnExit();
    device_->Present();
    frameTimes_.Record((WallSeconds() - frameStart) * 1000.0);
  }
}

void Game::OnExit() {
  if (settings_.screenshotPath.empty()) return;
  SavePng(device_->ReadPixels(), settings_.screenshotPath);
  std::printf("wrote %s\n", settings_.screenshotPath.c_str());
}

int Game::Run() {
  try {
    device_ = GraphicsDevice::Create(settings_.device);
    Initialize();
    LoadContent();
    lastClock_ = WallSeconds();
    while (!exitRequested_) {
      if (!device_->PollEvents()) {
        exitRequested_ = true;
        break;
      }
      Tick();
    }
    UnloadContent();
    owned_.clear();
    updateList_.clear();
    drawList_.clear();
    device_.reset();
  } catch (const std::exception& error) {
    std::fprintf(stderr, "error: %s\n", error.what());
    return 1;
  }
  return 0;
}

}  // namespace engine
