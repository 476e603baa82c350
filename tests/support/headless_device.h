#pragma once
// The GL tests' way to get a context: a headless device of a given size on a given backend
// (kAuto: the first headless backend that works), and the two headless backends as gtest
// parameters, for suites that run on both.

#include <memory>
#include <string>

#include <gtest/gtest.h>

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

// EGL and OSMesa, for INSTANTIATE_TEST_SUITE_P.
inline auto HeadlessBackends() {
  return ::testing::Values(engine::Backend::kEgl, engine::Backend::kOsmesa);
}

// Names a test instance after its backend ("egl", "osmesa").
inline std::string BackendParamName(const ::testing::TestParamInfo<engine::Backend>& info) {
  return engine::BackendName(info.param);
}

}  // namespace testing_support
