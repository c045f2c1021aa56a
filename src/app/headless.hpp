// A headless GL context with glskin's renderer on it: what `render`, `demo` and the tests draw with.
#pragma once

#include "context/context.hpp"
#include "gpu/gl_api.hpp"
#include "gpu/renderer.hpp"
#include "image/image.hpp"

#include <memory>
#include <string>

namespace glskin::app {

class HeadlessSession {
 public:
  // Creates the context (Auto: EGL, else OSMesa), loads the GL table and builds the renderer.
  // Returns "" or a one-line reason.
  std::string open(context::Backend backend);

  const std::string& backend_name() const { return backend_name_; }
  const std::string& gl_renderer() const { return gl_renderer_; }
  const gpu::GlApi& gl() const { return gl_; }
  gpu::Renderer& renderer() { return *renderer_; }

  // Reads the renderer's framebuffer into `out` (rows top to bottom). Reuses out's storage.
  void read_frame(image::Image& out);

 private:
  std::unique_ptr<context::Context> context_;
  gpu::GlApi gl_;
  std::unique_ptr<gpu::Renderer> renderer_;
  std::string backend_name_, gl_renderer_;
};

}  // namespace glskin::app
