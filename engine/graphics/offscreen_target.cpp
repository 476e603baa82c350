#include "engine/graphics/offscreen_target.h"

#include <stdexcept>
#include <string>

#include "engine/graphics/gl.h"

namespace engine {

OffscreenTarget::~OffscreenTarget() {
  Release();
}

void OffscreenTarget::Release() {
  if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
  if (color_) glDeleteRenderbuffers(1, &color_);
  if (depth_) glDeleteRenderbuffers(1, &depth_);
  framebuffer_ = color_ = depth_ = 0;
}

void OffscreenTarget::Resize(int width, int height, int samples) {
  Release();
  // Zero-sized attachments are incomplete; a 1x1 target stands in for a minimised surface.
  width_ = width > 0 ? width : 1;
  height_ = height > 0 ? height : 1;
  samples_ = samples > 0 ? samples : 0;
  glGenFramebuffers(1, &framebuffer_);
  glGenRenderbuffers(1, &color_);
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width_, height_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH_COMPONENT24, width_,
                                   height_);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("offscreen framebuffer " + std::to_string(width_) + "x" +
                             std::to_string(height_) + " with " + std::to_string(samples_) +
                             " samples is incomplete (status " + std::to_string(status) + ")");
  }
}

void OffscreenTarget::BlitColorTo(unsigned target) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
}

void OffscreenDevice::BeginFrame() {
  glBindFramebuffer(GL_FRAMEBUFFER, target_->Framebuffer());
  glViewport(0, 0, Width(), Height());
}

void OffscreenDevice::Present() {
  // At most one frame in flight: this frame is fenced, and the previous one must be finished before
  // the next begins. A software renderer otherwise queues whole frames and makes a later frame pay
  // for them, so most frames look cheap and a few very costly; waiting for this very frame instead
  // would stop the next frame's vertex work (on the calling thread) overlapping this one's pixels.
  GLsync finished = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
  if (inFlight_) {
    glClientWaitSync(static_cast<GLsync>(inFlight_), GL_SYNC_FLUSH_COMMANDS_BIT, 10'000'000'000ull);
    glDeleteSync(static_cast<GLsync>(inFlight_));
  }
  inFlight_ = finished;
  glFlush();
}

void OffscreenDevice::ReleaseTarget() {
  if (inFlight_) glDeleteSync(static_cast<GLsync>(inFlight_));
  inFlight_ = nullptr;
  target_.reset();
}

void OffscreenDevice::ResizeOffscreen(int width, int height) {
  if (!target_) target_ = std::make_unique<OffscreenTarget>();
  target_->Resize(width, height);
  SetSize(width, height);
}

}  // namespace engine
