#pragma once
// The GL tests' way to get a context: a headless device of a given size on a given backend
// (kAuto: the first headless backend that works).

#include <memory>

#include "engine/graphics/graphics_device.h"

namespace testing_support {

inline std::unique_ptr<engine::GraphicsDevice> MakeHeadlessDevice(engine::Backend backend,
                                                                  int width, int height) {
  engine::DeviceSettings settings;
  settings.backend = backend;
  settings.headless = true;
  settings.width = width;
  settings.height = height;
  return engine::GraphicsDevice::Create(settings);
}

}  // namespace testing_support
