#pragma once
// OffscreenTarget: a framebuffer object with an RGBA8 colour and a 24-bit depth renderbuffer,
// single-sampled or multisampled. Headless devices draw into a single-sampled one instead of a
// window's default framebuffer; a window on a hardware renderer draws into a multisampled one and
// resolves it into its back buffer (see GlfwDevice). OffscreenDevice is the GraphicsDevice
// behaviour the headless backends share: frames go to the target, and Present keeps at most one
// frame in flight, so that frame times count the rendering and not only its submission.

#include <memory>

#include "engine/graphics/graphics_device.h"

namespace engine {

class OffscreenTarget {
 public:
  OffscreenTarget() = default;
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  // (Re)creates the attachments with `samples` samples per pixel (0: single-sampled); throws
  // when the framebuffer is incomplete.
  void Resize(int width, int height, int samples = 0);
  unsigned Framebuffer() const { return framebuffer_; }
  int Width() const { return width_; }
  int Height() const { return height_; }
  int Samples() const { return samples_; }
  // Resolves the colour into the framebuffer `target` (0: the window's back buffer), same size.
  void BlitColorTo(unsigned target) const;

 private:
  void Release();
  unsigned framebuffer_ = 0;
  unsigned color_ = 0;
  unsigned depth_ = 0;
  int width_ = 0;
  int height_ = 0;
  int samples_ = 0;
};

class OffscreenDevice : public GraphicsDevice {
 public:
  void BeginFrame() override;
  void Present() override;
  void ResizeOffscreen(int width, int height) override;

 protected:
  using GraphicsDevice::GraphicsDevice;
  // Backends release the target (and the last frame's fence) while their context is current.
  void ReleaseTarget();
  unsigned ReadFramebuffer() const override { return target_->Framebuffer(); }

 private:
  std::unique_ptr<OffscreenTarget> target_;
  void* inFlight_ = nullptr;  // the previous frame's fence (a GLsync)
};

}  // namespace engine
