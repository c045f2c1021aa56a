#include "gpu/environment.hpp"

#include <algorithm>
#include <cmath>

namespace glskin::gpu {
namespace {

constexpr float kPi = 3.14159265358979f;

float smoothstep(float edge0, float edge1, float x) {
  const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// A rectangle in (azimuth, elevation), degrees, with edges softened over `soft` degrees, so the map
// has no hard step for the prefilter to alias on.
struct Softbox {
  float azimuth, elevation, half_width, half_height, radiance;
};
float softbox(const Softbox& box, float azimuth, float elevation) {
  constexpr float soft = 4.0f;
  float da = std::fabs(azimuth - box.azimuth);
  da = std::min(da, 360.0f - da);
  const float de = std::fabs(elevation - box.elevation);
  return box.radiance * (1.0f - smoothstep(box.half_width - soft, box.half_width, da)) *
         (1.0f - smoothstep(box.half_height - soft, box.half_height, de));
}

// Azimuth 0 faces +Z (towards a camera on the +Z axis looking at the origin), -90 is -X (that camera's
// left). Radiances are chosen so the studio alone lights a grey dielectric a little below the default key
// light, and metals see bright highlights to reflect.
float studio_radiance(glm::vec3 d) {
  const float azimuth = std::atan2(d.x, d.z) * 180.0f / kPi;
  const float elevation = std::asin(std::clamp(d.y, -1.0f, 1.0f)) * 180.0f / kPi;
  float l = 0.03f + 0.12f * smoothstep(-0.25f, 0.05f, d.y) + 0.07f * smoothstep(0.05f, 1.0f, d.y);
  // The key softbox sits where the default key light comes from (upper right front), so its reflection
  // and the light's highlight agree; a weaker fill on the left, a rim strip behind.
  l += softbox({26.0f, 37.0f, 20.0f, 14.0f, 3.0f}, azimuth, elevation);
  l += softbox({-60.0f, 15.0f, 16.0f, 12.0f, 1.0f}, azimuth, elevation);
  l += softbox({-150.0f, 12.0f, 7.0f, 28.0f, 2.5f}, azimuth, elevation);
  if (elevation > 65.0f) l += 0.8f * smoothstep(65.0f, 72.0f, elevation);  // ceiling panel
  return l;
}

}  // namespace

glm::vec3 equirect_direction(float u, float v) {
  const float phi = (u - 0.5f) * 2.0f * kPi, theta = v * kPi;
  const float s = std::sin(theta);
  return {s * std::sin(phi), std::cos(theta), -s * std::cos(phi)};
}

glm::vec2 equirect_uv(glm::vec3 d) {
  return {std::atan2(d.x, -d.z) * (0.5f / kPi) + 0.5f, std::acos(std::clamp(d.y, -1.0f, 1.0f)) / kPi};
}

glm::vec3 sample_bilinear(const EquirectImage& image, float u, float v) {
  const float x = u * static_cast<float>(image.width) - 0.5f;
  const float y =
      std::clamp(v * static_cast<float>(image.height) - 0.5f, 0.0f, static_cast<float>(image.height - 1));
  const float fx = std::floor(x), fy = std::floor(y);
  const float tx = x - fx, ty = y - fy;
  const auto wrap = [&](int i) { return ((i % image.width) + image.width) % image.width; };
  const int x0 = wrap(static_cast<int>(fx)), x1 = wrap(static_cast<int>(fx) + 1);
  const int y0 = static_cast<int>(fy), y1 = std::min(y0 + 1, image.height - 1);
  const glm::vec3 top = glm::mix(image.at(x0, y0), image.at(x1, y0), tx);
  const glm::vec3 bottom = glm::mix(image.at(x0, y1), image.at(x1, y1), tx);
  return glm::mix(top, bottom, ty);
}

EquirectImage make_studio_environment(int width) {
  EquirectImage image;
  image.width = width;
  image.height = width / 2;
  image.pixels.resize(static_cast<size_t>(image.width) * image.height);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const glm::vec3 d = equirect_direction((x + 0.5f) / image.width, (y + 0.5f) / image.height);
      image.pixels[static_cast<size_t>(y) * image.width + x] = glm::vec3(studio_radiance(d));
    }
  return image;
}

EquirectImage constant_environment(glm::vec3 radiance, int width) {
  EquirectImage image;
  image.width = width;
  image.height = width / 2;
  image.pixels.assign(static_cast<size_t>(image.width) * image.height, radiance);
  return image;
}

}  // namespace glskin::gpu
