// Crowd evaluation on the thread pool: ms per frame and evaluator joints per second (per thread) for
// N instances of MODEL, plus peak memory. Checks a few instances against a lone evaluator.
//   bench_crowd MODEL N THREADS FRAMES
#include "anim/evaluator.hpp"
#include "app/crowd.hpp"
#include "gltf/load.hpp"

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
