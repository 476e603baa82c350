#pragma once
// OffscreenTarget: a framebuffer object with an RGBA8 colour and a 24-bit depth renderbuffer.
// Headless devices draw into one instead of a window's default framebuffer.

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

}  // namespace engine
