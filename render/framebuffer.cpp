#include "render/framebuffer.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <utility>

namespace mw::render {
namespace {

void flipRows(std::vector<uint8_t>& rgba, int width, int height) {
  const size_t row = size_t(width) * 4;
  std::vector<uint8_t> tmp(row);
  for (int y = 0; y < height / 2; ++y) {
    uint8_t* a = rgba.data() + size_t(y) * row;
    uint8_t* b = rgba.data() + size_t(height - 1 - y) * row;
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
}

} // namespace

Framebuffer& Framebuffer::operator=(Framebuffer&& other) noexcept {
  if (this != &other) {
    release();
    width_ = other.width_;
    height_ = other.height_;
    samples_ = other.samples_;
    fbo_ = std::exchange(other.fbo_, 0);
    color_ = std::exchange(other.color_, 0);
    depth_ = std::exchange(other.depth_, 0);
  }
  return *this;
}

Framebuffer::~Framebuffer() { release(); }

void Framebuffer::release() {
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (color_) glDeleteRenderbuffers(1, &color_);
  if (depth_) glDeleteRenderbuffers(1, &depth_);
  fbo_ = color_ = depth_ = 0;
}

Result<Framebuffer> Framebuffer::create(int width, int height, const FramebufferOptions& options) {
  MW_ASSERT(width > 0 && height > 0, "Framebuffer::create needs a positive size");
  GLint maxSamples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  Framebuffer fb;
  fb.width_ = width;
  fb.height_ = height;
  fb.samples_ = std::clamp(options.samples, 1, std::max(1, int(maxSamples)));
  Status s = fb.allocate();
  if (!s) return s;
  return fb;
}

Status Framebuffer::resize(int width, int height) {
  MW_ASSERT(width > 0 && height > 0, "Framebuffer::resize needs a positive size");
  if (width == width_ && height == height_ && fbo_) return Status::ok();
  release();
  width_ = width;
  height_ = height;
  return allocate();
}

Status Framebuffer::allocate() {
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glGenRenderbuffers(1, &color_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_);
  if (samples_ > 1)
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width_, height_);
  else
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  if (samples_ > 1)
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH_COMPONENT24, width_, height_);
  else
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width_, height_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    release();
    return Status::error(ErrorKind::Internal, "offscreen framebuffer " + std::to_string(width_) + "x" +
                                                  std::to_string(height_) + " is incomplete (status " +
                                                  std::to_string(status) + ")");
  }
  return glStatus("Framebuffer::allocate");
}

void Framebuffer::bind() const {
  MW_ASSERT(fbo_ != 0, "bind() of an empty Framebuffer");
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, width_, height_);
}

void Framebuffer::blitToWindow(int x, int y) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  // A multisample resolve needs equal source and destination sizes: keep them equal.
  glBlitFramebuffer(0, 0, width_, height_, x, y, x + width_, y + height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

Status Framebuffer::readRgba(std::vector<uint8_t>& rgba) const {
  MW_ASSERT(fbo_ != 0, "readRgba() of an empty Framebuffer");
  GLuint source = fbo_;
  Framebuffer resolved;
  if (samples_ > 1) { // glReadPixels cannot read a multisampled buffer: resolve into a plain one
    auto r = Framebuffer::create(width_, height_, FramebufferOptions{1});
    if (!r) return r.status();
    resolved = std::move(r).value();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved.fbo_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    source = resolved.fbo_;
  }
  rgba.assign(size_t(width_) * size_t(height_) * 4, 0);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, source);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  flipRows(rgba, width_, height_);
  return glStatus("Framebuffer::readRgba");
}

Status readWindowPixels(int x, int y, int width, int height, std::vector<uint8_t>& rgba) {
  MW_ASSERT(width > 0 && height > 0, "readWindowPixels needs a positive size");
  rgba.assign(size_t(width) * size_t(height) * 4, 0);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(x, y, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  flipRows(rgba, width, height);
  // The window's alpha is whatever blending left there; a screenshot should be opaque.
  for (size_t i = 3; i < rgba.size(); i += 4) rgba[i] = 255;
  return glStatus("readWindowPixels");
}

} // namespace mw::render
