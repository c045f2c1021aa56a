#include "app/environment_option.hpp"

#include "image/hdr_io.hpp"

#include <chrono>
#include <cmath>
#include <map>
#include <mutex>

namespace glskin::app {
namespace {

std::mutex cache_mutex;
// Every environment this process has prefiltered, by its option value: a second job asking for it
// gets the same object (and the renderer, seeing the same pointer, does not upload it again).
std::map<std::string, std::shared_ptr<const gpu::PrefilteredEnvironment>>& cache() {
  static std::map<std::string, std::shared_ptr<const gpu::PrefilteredEnvironment>> environments;
  return environments;
}

std::string load(const std::string& value, std::shared_ptr<const gpu::PrefilteredEnvironment>& out) {
  const auto start = std::chrono::steady_clock::now();
  gpu::EquirectImage radiance;
  if (value == "studio") {
    // Made at twice the specular base and box-filtered down: the softboxes' edges stay smooth.
    radiance = gpu::make_studio_environment(2 * gpu::kSpecularBaseWidth);
  } else {
    image::HdrImage hdr;
    if (std::string e = image::read_equirect_hdr(value, hdr); !e.empty()) return value + ": " + e;
    radiance.width = hdr.width;
    radiance.height = hdr.height;
    radiance.pixels.resize(static_cast<size_t>(hdr.width) * hdr.height);
    for (size_t i = 0; i < radiance.pixels.size(); ++i) {
      const glm::vec3 c(hdr.rgb[3 * i], hdr.rgb[3 * i + 1], hdr.rgb[3 * i + 2]);
      // A NaN or infinite texel would spread over the whole prefiltered chain: refuse it.
      if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b))
        return value + ": the HDR image holds a non-finite value";
      radiance.pixels[i] = c;
    }
  }
  const double load_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  auto env = std::make_shared<gpu::PrefilteredEnvironment>(gpu::prefilter_environment(radiance, value));
  env->load_seconds = load_seconds;
  out = std::move(env);
  return "";
}

}  // namespace

std::string environment_from_option(const std::string& value,
                                    std::shared_ptr<const gpu::PrefilteredEnvironment>& out) {
  out = nullptr;
  if (value == "none") return "";
  if (value.empty()) return "expected studio, none or a .hdr file";
  std::lock_guard<std::mutex> lock(cache_mutex);
  auto& environments = cache();
  if (auto it = environments.find(value); it != environments.end()) {
    out = it->second;
    return "";
  }
  if (std::string e = load(value, out); !e.empty()) return e;
  environments[value] = out;
  return "";
}

std::shared_ptr<const gpu::PrefilteredEnvironment> studio_environment() {
  std::shared_ptr<const gpu::PrefilteredEnvironment> env;
  environment_from_option("studio", env);
  return env;
}

}  // namespace glskin::app
