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

void OffscreenTarget::Resize(int width, int height) {
  Release();
  // Zero-sized attachments are incomplete; a 1x1 target stands in for a minimised surface.
  width = width > 0 ? width : 1;
  height = height > 0 ? height : 1;
  glGenFramebuffers(1, &framebuffer_);
  glGenRenderbuffers(1, &color_);
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("offscreen framebuffer " + std::to_string(width) + "x" +
                             std::to_string(height) + " is incomplete (status " +
                             std::to_string(status) + ")");
  }
}

void OffscreenDevice::BeginFrame() {
  glBindFramebuffer(GL_FRAMEBUFFER, target_->Framebuffer());
  glViewport(0, 0, Width(), Height());
}

void OffscreenDevice::Present() {
  glFlush();
}

void OffscreenDevice::ResizeOffscreen(int width, int height) {
  if (!target_) target_ = std::make_unique<OffscreenTarget>();
  target_->Resize(width, height);
  SetSize(width, height);
}

}  // namespace engine
