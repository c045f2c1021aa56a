#include "gpu/framebuffer.hpp"

#include <algorithm>
#include <cstdio>

namespace glskin::gpu {

Framebuffer::Framebuffer(const GlApi& gl) : gl_(gl) {}

Framebuffer::~Framebuffer() {
  release();
}

void Framebuffer::release() {
  if (msaa_fbo_ != 0) gl_.DeleteFramebuffers(1, &msaa_fbo_);
  if (resolved_fbo_ != 0) gl_.DeleteFramebuffers(1, &resolved_fbo_);
  const GLuint renderbuffers[3] = {msaa_color_, msaa_depth_, resolved_color_};
  for (GLuint rb : renderbuffers) {
    if (rb != 0) gl_.DeleteRenderbuffers(1, &rb);
  }
  if (upload_fbo_ != 0) gl_.DeleteFramebuffers(1, &upload_fbo_);
  if (upload_texture_ != 0) gl_.DeleteTextures(1, &upload_texture_);
  msaa_fbo_ = msaa_color_ = msaa_depth_ = resolved_fbo_ = resolved_color_ = upload_fbo_ = upload_texture_ = 0;
  width_ = height_ = 0;
}

std::string Framebuffer::resize(int width, int height) {
  if (valid() && width == width_ && height == height_) return "";
  GLint max_size = 0;
  gl_.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (width <= 0 || height <= 0 || width > max_size || height > max_size) {
    return "framebuffer size " + std::to_string(width) + "x" + std::to_string(height) + " is outside 1.." +
           std::to_string(max_size);
  }
  release();
  GLint max_samples = 0;
  gl_.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  const GLsizei samples = std::min(kSamples, static_cast<int>(max_samples));

  gl_.GenRenderbuffers(1, &msaa_color_);
  gl_.BindRenderbuffer(GL_RENDERBUFFER, msaa_color_);
  gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  gl_.GenRenderbuffers(1, &msaa_depth_);
  gl_.BindRenderbuffer(GL_RENDERBUFFER, msaa_depth_);
  gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
  gl_.GenFramebuffers(1, &msaa_fbo_);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
  gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color_);
  gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth_);
  const GLenum msaa_status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);

  gl_.GenRenderbuffers(1, &resolved_color_);
  gl_.BindRenderbuffer(GL_RENDERBUFFER, resolved_color_);
  gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  gl_.GenFramebuffers(1, &resolved_fbo_);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, resolved_fbo_);
  gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolved_color_);
  const GLenum resolved_status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
  gl_.BindRenderbuffer(GL_RENDERBUFFER, 0);

  if (msaa_status != GL_FRAMEBUFFER_COMPLETE || resolved_status != GL_FRAMEBUFFER_COMPLETE) {
    release();
    char text[96];
    std::snprintf(text, sizeof text, "framebuffer incomplete (status 0x%04x, 0x%04x)", msaa_status,
                  resolved_status);
    return text;
  }
  width_ = width;
  height_ = height;
  bind();
  return "";
}

void Framebuffer::bind() const {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
  gl_.Viewport(0, 0, width_, height_);
}

void Framebuffer::resolve() const {
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved_fbo_);
  gl_.BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void Framebuffer::write_rgba(const std::vector<uint8_t>& rgba) {
  const size_t row = static_cast<size_t>(width_) * 4;
  if (!valid() || rgba.size() != row * static_cast<size_t>(height_)) return;
  upload_rows_.resize(rgba.size());
  for (int y = 0; y < height_; ++y)
    std::copy_n(rgba.data() + static_cast<size_t>(height_ - 1 - y) * row, row,
                upload_rows_.data() + static_cast<size_t>(y) * row);
  if (upload_texture_ == 0) {
    gl_.GenTextures(1, &upload_texture_);
    gl_.GenFramebuffers(1, &upload_fbo_);
  }
  gl_.BindTexture(GL_TEXTURE_2D, upload_texture_);
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width_, height_, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 upload_rows_.data());
  gl_.BindTexture(GL_TEXTURE_2D, 0);
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, upload_fbo_);
  gl_.FramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, upload_texture_, 0);
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, msaa_fbo_);
  gl_.BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
}

void Framebuffer::read_rgba(std::vector<uint8_t>& rgba) const {
  if (valid()) resolve();
  read_resolved_rgba(rgba);
}

void Framebuffer::read_resolved_rgba(std::vector<uint8_t>& rgba) const {
  const size_t row = static_cast<size_t>(width_) * 4;
  rgba.resize(row * static_cast<size_t>(height_));
  if (!valid()) return;
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, resolved_fbo_);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  // GL's row 0 is the bottom one: swap rows in place so row 0 is the top.
  for (int y = 0; y < height_ / 2; ++y) {
    uint8_t* top = rgba.data() + static_cast<size_t>(y) * row;
    uint8_t* bottom = rgba.data() + static_cast<size_t>(height_ - 1 - y) * row;
    std::swap_ranges(top, top + row, bottom);
  }
  gl_.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
}

void Framebuffer::blit_to(GLuint target, int target_width, int target_height) const {
  if (!valid()) return;
  resolve();
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, resolved_fbo_);
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
  gl_.BlitFramebuffer(0, 0, width_, height_, 0, 0, target_width, target_height, GL_COLOR_BUFFER_BIT,
                      GL_LINEAR);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
}

}  // namespace glskin::gpu
