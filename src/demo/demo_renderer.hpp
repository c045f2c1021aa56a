// Draws a DemoScene with the skinned renderer (meshes, unskinned) and DebugLines (the overlay).
#pragma once

#include "demo/demo_scene.hpp"
#include "gpu/debug_lines.hpp"
#include "gpu/gl_api.hpp"
#include "gpu/renderer.hpp"

#include <string>

namespace glskin::demo {

class DemoRenderer {
 public:
  // Both must outlive this object; the context must be current.
  DemoRenderer(const gpu::GlApi& gl, gpu::Renderer& renderer) : renderer_(renderer), lines_(gl) {}

  // Uploads the scene's meshes and draws them and the lines into renderer.framebuffer() at
  // width x height. Returns "" or the reason.
  std::string render(const DemoScene& scene, int width, int height);

 private:
  gpu::Renderer& renderer_;
  gpu::DebugLines lines_;
};

}  // namespace glskin::demo
