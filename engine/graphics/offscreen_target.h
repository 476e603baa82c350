#pragma once
// OffscreenTarget: a framebuffer object with an RGBA8 colour and a 24-bit depth renderbuffer.
// Headless devices draw into one instead of a window's default framebuffer; OffscreenDevice is
// the GraphicsDevice behaviour they share (frames go to the target, Present only flushes).

#include <memory>

#include "engine/graphics/graphics_device.h"

namespace engine {

class OffscreenTarget {
 public:
  OffscreenTarget() = default;
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  // (Re)creates the attachments; throws when the framebuffer is incomplete.
  void Resize(int width, int height);
  unsigned Framebuffer() const { return framebuffer_; }

 private:
  void Release();
  unsigned framebuffer_ = 0;
  unsigned color_ = 0;
  unsigned depth_ = 0;
};

class OffscreenDevice : public GraphicsDevice {
 public:
  void BeginFrame() override;
  void Present() override;
  void ResizeOffscreen(int width, int height) override;

 protected:
  using GraphicsDevice::GraphicsDevice;
  // Backends release the target while their context is still current.
  void ReleaseTarget() { target_.reset(); }
  unsigned ReadFramebuffer() const override { return target_->Framebuffer(); }

 private:
  std::unique_ptr<OffscreenTarget> target_;
};

}  // namespace engine
