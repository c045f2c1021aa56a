// Crowd evaluation on the thread pool: ms per frame and evaluator joints per second (per thread) for
// N instances of MODEL, plus peak memory. Checks a few instances against a lone evaluator.
//   bench_crowd MODEL N THREADS FRAMES [egl|osmesa WIDTH HEIGHT]   (GLSKIN_CROWD_PNG=path saves the last
//   frame)
// With a backend it also draws every frame (Renderer::upload_crowd + draw_crowd + read back) and
// prints ms per frame for evaluation, upload and draw.
#include "anim/evaluator.hpp"
#include "app/crowd.hpp"
#include "context/context.hpp"
#include "gltf/load.hpp"
#include "gpu/renderer.hpp"
#include "image/png_io.hpp"

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace glskin;

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: bench_crowd MODEL N THREADS FRAMES\n");
    return 2;
  }
  scene::Asset asset;
  if (std::string e = gltf::load(argv[1], asset); !e.empty()) {
    std::fprintf(stderr, "%s\n", e.c_str());
    return 1;
  }
  app::CrowdOptions options;
  options.count = std::atoi(argv[2]);
  options.threads = std::atoi(argv[3]);
  const int frames = std::atoi(argv[4]);
  app::Crowd crowd(asset, 0, options);
  crowd.evaluate(0.0f);
  const auto start = std::chrono::steady_clock::now();
  for (int f = 0; f < frames; ++f) crowd.evaluate(static_cast<float>(f) / 60.0f);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // Instance i's palettes = a lone evaluator's at the same time, translated by the grid offset.
  const float t = static_cast<float>(frames - 1) / 60.0f;
  int bad = 0;
  for (int i : {0, crowd.instances() / 2, crowd.instances() - 1}) {
    anim::Evaluator lone(asset);
    const float duration = asset.animations.empty() ? 0.0f : asset.animations[0].duration;
    const float offset_time = duration * std::fmod(0.6180339887f * static_cast<float>(i), 1.0f);
    const anim::Pose& p = lone.evaluate(asset.animations.empty() ? -1 : 0,
                                        duration > 0 ? std::fmod(t + offset_time, duration) : t);
    const glm::mat4* got = crowd.palettes().data() + static_cast<size_t>(i) * crowd.joints_per_instance();
    for (size_t j = 0; !p.palettes.empty() && j < p.palettes[0].size(); ++j) {
      glm::mat4 want = p.palettes[0][j];
      want[3] += glm::vec4(crowd.offset(i), 0.0f);
      for (int c = 0; c < 4; ++c)
        if (glm::length(got[j][c] - want[c]) > 1e-5f) ++bad;
    }
  }
  if (argc >= 8) {
    context::Backend backend;
    if (!context::parse_backend(argv[5], backend)) return 2;
    std::string error;
    std::unique_ptr<context::Context> ctx = context::create_headless(backend, &error);
    if (!ctx) {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 1;
    }
    gpu::GlApi gl;
    if (std::string e = gpu::load_gl_api(gl, reinterpret_cast<gpu::ProcLoader>(ctx->proc_loader()));
        !e.empty())
      return 1;
    gpu::RenderOptions ro;
    ro.width = std::atoi(argv[6]);
    ro.height = std::atoi(argv[7]);
    glm::vec3 lo, hi;
    crowd.bounds(lo, hi);
    const gpu::Camera camera = gpu::frame_bounds(lo, hi, static_cast<float>(ro.width) / ro.height);
    std::vector<int> skin_begin;
    for (size_t k = 0; k < asset.skins.size(); ++k)
      skin_begin.push_back(crowd.skin_begin(static_cast<int>(k)));
    std::vector<uint8_t> rgba;
    gpu::Renderer renderer(gl);
    if (std::string e = renderer.upload(asset); !e.empty()) {
      std::fprintf(stderr, "%s\n", e.c_str());
      return 1;
    }
    double eval_s = 0, upload_s = 0, draw_s = 0;
    const int render_frames = std::max(1, frames / 10);
    for (int f = -1; f < render_frames; ++f) {  // one warm-up frame
      const auto t0 = std::chrono::steady_clock::now();
      crowd.evaluate(static_cast<float>(f + 1) / 30.0f);
      const auto t1 = std::chrono::steady_clock::now();
      if (std::string e = renderer.upload_crowd(crowd.palettes()); !e.empty()) return 1;
      gl.Finish();
      const auto t2 = std::chrono::steady_clock::now();
      if (std::string e = renderer.draw_crowd(asset, 0, crowd.pose(0), crowd.instances(),
                                              crowd.joints_per_instance(), skin_begin, camera, ro);
          !e.empty()) {
        std::fprintf(stderr, "%s\n", e.c_str());
        return 1;
      }
      renderer.framebuffer().read_rgba(rgba);
      const auto t3 = std::chrono::steady_clock::now();
      if (f < 0) continue;
      eval_s += std::chrono::duration<double>(t1 - t0).count();
      upload_s += std::chrono::duration<double>(t2 - t1).count();
      draw_s += std::chrono::duration<double>(t3 - t2).count();
    }
    if (const char* png = std::getenv("GLSKIN_CROWD_PNG"))  // the last frame, to look at
      image::write_png(png, image::Image{ro.width, ro.height, rgba});
    size_t lit = 0;  // pixels not the background: the crowd is on screen
    for (size_t p = 0; p + 3 < rgba.size(); p += 4)
      if (rgba[p] != 0x30 || rgba[p + 1] != 0x34 || rgba[p + 2] != 0x3c) ++lit;
    std::printf(
        "crowd_render %s %dx%d instances %d frames %d eval_ms %.2f upload_ms %.2f draw_ms %.2f "
        "(one instanced draw per primitive, read-back included) covered_pixels %zu\n",
        argv[5], ro.width, ro.height, crowd.instances(), render_frames, 1000 * eval_s / render_frames,
        1000 * upload_s / render_frames, 1000 * draw_s / render_frames, lit);
  }
  struct rusage usage {};
  getrusage(RUSAGE_SELF, &usage);
  const double joints = static_cast<double>(crowd.instances()) * crowd.joints_per_instance();
  std::printf(
      "crowd %s instances %d threads %d eval_ms_per_frame %.3f joints_per_s %.3g joints_per_s_per_thread "
      "%.3g "
      "peak_rss_mb %.1f check %s\n",
      argv[1], crowd.instances(), crowd.threads(), 1000.0 * s / frames, joints * frames / s,
      joints * frames / s / crowd.threads(), usage.ru_maxrss / 1024.0, bad == 0 ? "ok" : "MISMATCH");
  return bad == 0 ? 0 : 1;
}
