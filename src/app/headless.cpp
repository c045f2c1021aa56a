#include "app/headless.hpp"

namespace glskin::app {

std::string HeadlessSession::open(context::Backend backend) {
  std::string error;
  context_ = context::create_headless(backend, &error);
  if (!context_) return error;
  error = gpu::load_gl_api(gl_, reinterpret_cast<gpu::ProcLoader>(context_->proc_loader()));
  if (!error.empty()) return context_->backend_name() + ": " + error;
  backend_name_ = context_->backend_name();
  const GLubyte* renderer = gl_.GetString(GL_RENDERER);
  gl_renderer_ = renderer ? reinterpret_cast<const char*>(renderer) : "unknown";
  renderer_ = std::make_unique<gpu::Renderer>(gl_);
  return {};
}

void HeadlessSession::read_frame(image::Image& out) {
  gpu::Framebuffer& fb = renderer_->framebuffer();
  out.width = fb.width();
  out.height = fb.height();
  fb.read_rgba(out.rgba);
}

}  // namespace glskin::app
