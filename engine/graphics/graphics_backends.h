#pragma once
// The backend factories behind GraphicsDevice::Create. Each throws std::runtime_error with a
// message naming the backend and the problem when it cannot make a GL 3.3 core context.

#include <memory>

#include "engine/graphics/graphics_device.h"

namespace engine {

std::unique_ptr<GraphicsDevice> CreateGlfwDevice(const DeviceSettings& settings);
std::unique_ptr<GraphicsDevice> CreateEglDevice(const DeviceSettings& settings);
std::unique_ptr<GraphicsDevice> CreateOsmesaDevice(const DeviceSettings& settings);

}  // namespace engine
