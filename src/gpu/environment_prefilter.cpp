// GGX prefiltering of an equirectangular environment into a mip chain, on the CPU (no GL context
// needed, and fast enough on two cores: a 1024 x 512 map in well under a second). Filtered importance
// sampling (Krivanek & Colbert 2008): each GGX sample reads a box-filtered pyramid of the source at the
// level whose texel covers the sample's solid angle, so 64 samples give a smooth result.
#include "gpu/environment.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>

namespace glskin::gpu {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr int kSamples = 64;

// Area resampling to width x width/2: each target texel averages the source texels it covers (or, for a
// smaller source, samples it bilinearly).
EquirectImage resample(const EquirectImage& source, int width) {
  EquirectImage out;
  out.width = width;
  out.height = width / 2;
  out.pixels.resize(static_cast<size_t>(out.width) * out.height);
  for (int y = 0; y < out.height; ++y) {
    const int y0 = y * source.height / out.height;
    const int y1 = std::max(y0 + 1, (y + 1) * source.height / out.height);
    for (int x = 0; x < out.width; ++x) {
      glm::vec3 c(0.0f);
      if (source.width >= out.width && source.height >= out.height) {
        const int x0 = x * source.width / out.width;
        const int x1 = std::max(x0 + 1, (x + 1) * source.width / out.width);
        for (int sy = y0; sy < y1; ++sy)
          for (int sx = x0; sx < x1; ++sx) c += source.at(sx, sy);
        c /= static_cast<float>((x1 - x0) * (y1 - y0));
      } else {
        c = sample_bilinear(source, (x + 0.5f) / out.width, (y + 0.5f) / out.height);
      }
      out.pixels[static_cast<size_t>(y) * out.width + x] = c;
    }
  }
  return out;
}

EquirectImage half(const EquirectImage& in) {
  EquirectImage out;
  out.width = std::max(in.width / 2, 1);
  out.height = std::max(in.height / 2, 1);
  out.pixels.resize(static_cast<size_t>(out.width) * out.height);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const int x0 = std::min(2 * x, in.width - 1), x1 = std::min(2 * x + 1, in.width - 1);
      const int y0 = std::min(2 * y, in.height - 1), y1 = std::min(2 * y + 1, in.height - 1);
      out.pixels[static_cast<size_t>(y) * out.width + x] =
          0.25f * (in.at(x0, y0) + in.at(x1, y0) + in.at(x0, y1) + in.at(x1, y1));
    }
  return out;
}

float radical_inverse(uint32_t bits) {
  bits = (bits << 16u) | (bits >> 16u);
  bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
  bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
  bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
  bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
  return static_cast<float>(bits) * 2.3283064365386963e-10f;
}

// One GGX sample in the frame of n = v = +Z (the split-sum assumption): direction l, weight n.l and
// the pyramid level to read it from.
struct Sample {
  glm::vec3 l;
  float weight;
  float lod;
};

std::vector<Sample> ggx_samples(float roughness, int base_texels) {
  const float alpha = roughness * roughness, a2 = alpha * alpha;
  const float texel_solid_angle = 4.0f * kPi / static_cast<float>(base_texels);
  std::vector<Sample> samples;
  for (int i = 0; i < kSamples; ++i) {
    const float xi1 = (i + 0.5f) / kSamples, xi2 = radical_inverse(static_cast<uint32_t>(i));
    const float cos_theta = std::sqrt((1.0f - xi1) / (1.0f + (a2 - 1.0f) * xi1));
    const float sin_theta = std::sqrt(std::max(0.0f, 1.0f - cos_theta * cos_theta));
    const float phi = 2.0f * kPi * xi2;
    const glm::vec3 h(sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta);
    const glm::vec3 l = 2.0f * h.z * h - glm::vec3(0, 0, 1);
    if (l.z <= 0.0f) continue;
    // pdf(l) = D(n.h) n.h / (4 v.h) = D / 4 here (n.h = v.h).
    const float f = cos_theta * cos_theta * (a2 - 1.0f) + 1.0f;
    const float pdf = a2 / (kPi * f * f) / 4.0f;
    const float sample_solid_angle = 1.0f / (static_cast<float>(kSamples) * pdf);
    const float lod = std::max(0.0f, 0.5f * std::log2(sample_solid_angle / texel_solid_angle) + 1.0f);
    samples.push_back({l, l.z, lod});
  }
  return samples;
}

glm::vec3 sample_pyramid(const std::vector<EquirectImage>& pyramid, glm::vec2 uv, float lod) {
  lod = std::min(lod, static_cast<float>(pyramid.size() - 1));
  const int l0 = static_cast<int>(lod);
  const int l1 = std::min(l0 + 1, static_cast<int>(pyramid.size()) - 1);
  const glm::vec3 a = sample_bilinear(pyramid[l0], uv.x, uv.y);
  if (l1 == l0) return a;
  return glm::mix(a, sample_bilinear(pyramid[l1], uv.x, uv.y), lod - static_cast<float>(l0));
}

EquirectImage prefilter_level(const std::vector<EquirectImage>& pyramid, int width, float roughness) {
  const std::vector<Sample> samples = ggx_samples(roughness, pyramid[0].width * pyramid[0].height);
  float total = 0.0f;
  for (const Sample& s : samples) total += s.weight;
  EquirectImage out;
  out.width = width;
  out.height = std::max(width / 2, 1);
  out.pixels.resize(static_cast<size_t>(out.width) * out.height);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const glm::vec3 n = equirect_direction((x + 0.5f) / out.width, (y + 0.5f) / out.height);
      const glm::vec3 up = std::fabs(n.y) < 0.999f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
      const glm::vec3 t = glm::normalize(glm::cross(up, n)), b = glm::cross(n, t);
      glm::vec3 sum(0.0f);
      for (const Sample& s : samples) {
        const glm::vec3 l = t * s.l.x + b * s.l.y + n * s.l.z;
        sum += s.weight * sample_pyramid(pyramid, equirect_uv(l), s.lod);
      }
      out.pixels[static_cast<size_t>(y) * out.width + x] = sum / total;
    }
  return out;
}

}  // namespace

PrefilteredEnvironment prefilter_environment(const EquirectImage& radiance, std::string name) {
  const auto start = std::chrono::steady_clock::now();
  PrefilteredEnvironment env;
  env.name = std::move(name);
  shared_brdf_lut();  // made on the first environment, so --timings counts it with the prefiltering
  std::vector<EquirectImage> pyramid{resample(radiance, kSpecularBaseWidth)};
  while (pyramid.back().height > 1) pyramid.push_back(half(pyramid.back()));
  env.radiance_sh = project_sh9(pyramid[0]);
  env.irradiance = constant_environment(glm::vec3(0.0f), kIrradianceWidth);
  for (int y = 0; y < env.irradiance.height; ++y)
    for (int x = 0; x < env.irradiance.width; ++x) {
      const glm::vec3 n =
          equirect_direction((x + 0.5f) / env.irradiance.width, (y + 0.5f) / env.irradiance.height);
      env.irradiance.pixels[static_cast<size_t>(y) * env.irradiance.width + x] =
          sh9_irradiance(env.radiance_sh, n) / kPi;
    }
  env.specular.push_back(pyramid[0]);  // roughness 0: the mirror image itself
  for (int level = 1; level < kSpecularLevels; ++level)
    env.specular.push_back(prefilter_level(pyramid, kSpecularBaseWidth >> level,
                                           static_cast<float>(level) / (kSpecularLevels - 1)));
  env.prefilter_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return env;
}

}  // namespace glskin::gpu
