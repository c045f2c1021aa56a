// Headless frames per second: evaluate + draw + read back (glReadPixels of the resolved image) of a
// model's first animation at WIDTH × HEIGHT, FRAMES frames, on the EGL or OSMesa backend.
//   bench_render egl|osmesa MODEL FRAMES [WIDTH HEIGHT] [lbs|dqs]
#include "anim/evaluator.hpp"
#include "context/context.hpp"
#include "gltf/load.hpp"
#include "gpu/renderer.hpp"
#include "skin/bounds.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace glskin;

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: bench_render egl|osmesa MODEL FRAMES [WIDTH HEIGHT] [lbs|dqs]\n");
    return 2;
  }
  context::Backend backend;
  if (!context::parse_backend(argv[1], backend)) return 2;
  const int frames = std::atoi(argv[3]);
  gpu::RenderOptions options;
  options.width = argc > 5 ? std::atoi(argv[4]) : 512;
  options.height = argc > 5 ? std::atoi(argv[5]) : 512;
  if (argc > 6 && !gpu::parse_skinning(argv[6], options.skinning)) return 2;

  scene::Asset asset;
  if (std::string e = gltf::load(argv[2], asset); !e.empty()) {
    std::fprintf(stderr, "%s\n", e.c_str());
    return 1;
  }
  std::string error;
  std::unique_ptr<context::Context> context = context::create_headless(backend, &error);
  if (!context) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  gpu::GlApi gl;
  if (std::string e = gpu::load_gl_api(gl, reinterpret_cast<gpu::ProcLoader>(context->proc_loader()));
      !e.empty()) {
    std::fprintf(stderr, "%s\n", e.c_str());
    return 1;
  }
  const int animation = asset.animations.empty() ? -1 : 0;
  const int scene = asset.default_scene < 0 ? 0 : asset.default_scene;
  glm::vec3 lo(-1.0f), hi(1.0f);
  skin::animated_bounds(asset, scene, animation, 8, lo, hi);
  const gpu::Camera camera =
      gpu::frame_bounds(lo, hi, static_cast<float>(options.width) / static_cast<float>(options.height));
  const float duration = animation >= 0 ? asset.animations[0].duration : 1.0f;
  std::vector<uint8_t> rgba;
  {
    gpu::Renderer renderer(gl);
    if (std::string e = renderer.upload(asset); !e.empty()) {
      std::fprintf(stderr, "%s\n", e.c_str());
      return 1;
    }
    anim::Evaluator ev(asset);
    auto start = std::chrono::steady_clock::now();
    for (int f = -3; f < frames; ++f) {  // three warm-up frames (shader compile, first allocations)
      if (f == 0) start = std::chrono::steady_clock::now();
      const float t = duration > 0.0f ? std::fmod(static_cast<float>(f + 3) / 30.0f, duration) : 0.0f;
      renderer.draw(asset, scene, ev.evaluate(animation, t), camera, options);
      renderer.framebuffer().read_rgba(rgba);
      if (f == frames - 1) {
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::printf("render %s %s %dx%d frames %d fps %.2f ms_per_frame %.3f renderer %s\n", argv[1], argv[2],
                    options.width, options.height, frames, frames / s, 1000.0 * s / frames,
                    reinterpret_cast<const char*>(gl.GetString(GL_RENDERER)));
      }
    }
  }
  return 0;
}
