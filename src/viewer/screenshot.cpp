#include "viewer/screenshot.hpp"

#include <cstdio>
#include <filesystem>

namespace glskin::viewer {

void read_back_buffer(const gpu::GlApi& gl, int width, int height, image::Image& out) {
  out.width = width;
  out.height = height;
  out.rgba.resize(static_cast<size_t>(width) * height * 4);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  gl.ReadBuffer(GL_BACK);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
  image::flip_rows(out);
  for (size_t i = 3; i < out.rgba.size(); i += 4) out.rgba[i] = 255;
}

std::string next_free_path(const std::string& folder, const std::string& stem) {
  char name[64];
  for (int i = 1; i <= 9999; ++i) {
    std::snprintf(name, sizeof name, "_%04d.png", i);
    const std::filesystem::path path = std::filesystem::path(folder) / (stem + name);
    std::error_code ec;
    if (!std::filesystem::exists(path, ec) && !ec) return path.string();
  }
  return {};
}

}  // namespace glskin::viewer
