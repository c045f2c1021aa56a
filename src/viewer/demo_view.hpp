// `glskin view --demo NAME`: one of the lecture's demo pictures (src/demo) in the window, played on
// the viewer's clock. The demo defines its own camera and overlay, so the orbit camera, skeleton and
// joint tools do not apply to it.
//
// Built against glskin_demo when that library exists; otherwise select() says the demos are not in
// this build, and the rest of the viewer is unchanged.
#pragma once

#include "gpu/gl_api.hpp"
#include "gpu/renderer.hpp"

#include <memory>
#include <string>
#include <vector>

namespace glskin::viewer {

class DemoView {
 public:
  DemoView(const gpu::GlApi& gl, gpu::Renderer& renderer);
  ~DemoView();

  // Picks the demo called `name`. Returns "" or the reason (no such demo: the names there are).
  std::string select(const std::string& name);
  bool active() const;
  float duration() const;  // 0 = a still picture
  bool loops() const;
  float default_time() const;
  const char* name() const;
  const char* summary() const;
  const std::vector<std::string>& legend() const;  // from the last render

  // Builds the demo at `time` for width x height and draws it into the renderer's framebuffer (as
  // `glskin demo` does). The demo scene is rebuilt and uploaded each frame: it is generated geometry.
  std::string render(float time, int width, int height);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace glskin::viewer
