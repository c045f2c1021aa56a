// The offscreen target every frame is drawn into, on every backend: 4x MSAA RGBA8 colour + depth24,
// resolved into a single-sample RGBA8 framebuffer that is read back. Rendering into our own FBO
// (never the backend's default framebuffer) is what makes EGL and OSMesa images byte-identical.
#pragma once

#include "gpu/gl_api.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace glskin::gpu {

class Framebuffer {
 public:
  static constexpr int kSamples = 4;

  explicit Framebuffer(const GlApi& gl);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  // (Re)allocates the attachments for width x height; a no-op when the size is unchanged.
  // Returns "" on success, else the reason (bad size, incomplete framebuffer).
  std::string resize(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }
  bool valid() const { return msaa_fbo_ != 0; }

  // Binds the multisampled framebuffer for drawing and sets the viewport to cover it.
  void bind() const;
  // Resolves the samples into the single-sample framebuffer (a blit).
  void resolve() const;
  // Resolves, then reads RGBA8 pixels with rows top to bottom (GL's rows are bottom-up).
  // `rgba` is resized to width * height * 4; it allocates only when it grows.
  void read_rgba(std::vector<uint8_t>& rgba) const;
  // The read alone, of what the last resolve() left (so a frame loop can time the two apart).
  void read_resolved_rgba(std::vector<uint8_t>& rgba) const;
  // The reverse: replaces the picture with `rgba` (rows top to bottom, width * height * 4 bytes), so
  // what the CPU drew over a read-back frame (labels, joint names) reaches the window. Uploaded into a
  // texture and blitted into the multisampled framebuffer, whose samples it replicates, so the next
  // resolve gives back exactly these bytes. Ignored when the size does not match.
  void write_rgba(const std::vector<uint8_t>& rgba);
  // Resolves, then copies the image into framebuffer `target` (0 = a window's back buffer)
  // scaled to target_width x target_height.
  void blit_to(GLuint target, int target_width, int target_height) const;
  GLuint resolved_fbo() const { return resolved_fbo_; }
  GLuint msaa_fbo() const { return msaa_fbo_; }  // for reading other attachments (depth_readback.hpp)

 private:
  void release();

  const GlApi& gl_;
  int width_ = 0;
  int height_ = 0;
  GLuint msaa_fbo_ = 0;
  GLuint msaa_color_ = 0;
  GLuint msaa_depth_ = 0;
  GLuint resolved_fbo_ = 0;
  GLuint resolved_color_ = 0;
  GLuint upload_fbo_ = 0, upload_texture_ = 0;  // write_rgba's source, made on first use
  std::vector<uint8_t> upload_rows_;            // rgba flipped bottom-up for GL
};

}  // namespace glskin::gpu
