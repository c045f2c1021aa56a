// The same frame on EGL and on OSMesa: both render into gpu::Framebuffer, so on llvmpipe the bytes
// are identical (DESIGN.md). Each backend gets its own context and function table, in turn.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "context/context.hpp"
#include "gpu/renderer.hpp"
#include "gpu_test_util.hpp"

namespace glskin::gpu {
namespace {

// Renders the bent tube at 96x72 with `backend`; returns "" and fills `image`, or the reason.
std::string render_with(context::Backend backend, std::vector<uint8_t>& image, std::string& renderer_name) {
  std::string error;
  std::unique_ptr<context::Context> context = context::create_headless(backend, &error);
  if (!context) return "no context: " + error;
  GlApi gl;
  if (std::string e = load_gl_api(gl, reinterpret_cast<ProcLoader>(context->proc_loader())); !e.empty())
    return e;
  renderer_name = reinterpret_cast<const char*>(gl.GetString(GL_RENDERER));
  const scene::Asset asset = test::two_joint_tube();
  const anim::Pose pose = test::bent_pose(asset, 35.0f);
  RenderOptions options;
  options.width = 96;
  options.height = 72;
  {
    Renderer renderer(gl);  // destroyed while its context is still current
    if (std::string e = renderer.upload(asset); !e.empty()) return e;
    const Camera camera = frame_bounds({-1, 0, -0.3f}, {0.3f, 2, 0.3f}, 96.0f / 72.0f);
    if (std::string e = renderer.draw(asset, 0, pose, camera, options); !e.empty()) return e;
    renderer.framebuffer().read_rgba(image);
  }
  return gl.GetError() == GL_NO_ERROR ? "" : "GL error";
}

TEST(GpuBackends, EglAndOsMesaGiveTheSameBytes) {
  std::vector<uint8_t> egl, osmesa;
  std::string egl_renderer, osmesa_renderer;
  ASSERT_EQ(render_with(context::Backend::Egl, egl, egl_renderer), "");
  ASSERT_EQ(render_with(context::Backend::OsMesa, osmesa, osmesa_renderer), "");
  ASSERT_EQ(egl.size(), static_cast<size_t>(96 * 72 * 4));
  ASSERT_EQ(osmesa.size(), egl.size());
  // Not trivially equal: the tube is there (some pixels differ from the top-left background one).
  size_t drawn = 0;
  for (size_t i = 0; i < egl.size(); i += 4) drawn += egl[i] != egl[0];
  EXPECT_GT(drawn, 200u);
  if (egl_renderer.find("llvmpipe") == std::string::npos || osmesa_renderer != egl_renderer) {
    GTEST_SKIP() << "byte equality holds on llvmpipe only; EGL uses " << egl_renderer;
  }
  size_t differ = 0;
  for (size_t i = 0; i < egl.size(); ++i) differ += egl[i] != osmesa[i];
  EXPECT_EQ(differ, 0u) << "of " << egl.size() << " bytes";
}

}  // namespace
}  // namespace glskin::gpu
