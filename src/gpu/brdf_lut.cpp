// The split-sum BRDF table (Karis 2013, "Real Shading in Unreal Engine 4"), with the glTF BRDF's
// height-correlated Smith visibility, as the Khronos glTF Sample Viewer's ibl_filtering.frag computes it.
#include "gpu/environment.hpp"

#include <cmath>
#include <cstdint>

namespace glskin::gpu {
namespace {

constexpr double kPi = 3.14159265358979323846;

double radical_inverse(uint32_t bits) {
  bits = (bits << 16u) | (bits >> 16u);
  bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
  bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
  bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
  bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
  return static_cast<double>(bits) * 2.3283064365386963e-10;
}

// shaders/mesh.frag visibility_smith.
double visibility(double n_dot_l, double n_dot_v, double alpha) {
  const double a2 = alpha * alpha;
  const double gl = n_dot_v * std::sqrt(n_dot_l * n_dot_l * (1.0 - a2) + a2);
  const double gv = n_dot_l * std::sqrt(n_dot_v * n_dot_v * (1.0 - a2) + a2);
  return gl + gv > 0.0 ? 0.5 / (gl + gv) : 0.0;
}

}  // namespace

glm::vec2 brdf_dfg(float n_dot_v_in, float roughness, int samples) {
  const double n_dot_v = std::max(static_cast<double>(n_dot_v_in), 1e-4);
  const double alpha = static_cast<double>(roughness) * roughness;
  const glm::dvec3 v(std::sqrt(1.0 - n_dot_v * n_dot_v), 0.0, n_dot_v);
  double a = 0.0, b = 0.0;
  for (int i = 0; i < samples; ++i) {
    // GGX importance sample of h (pdf D n.h), Hammersley point i.
    const double xi1 = (i + 0.5) / samples, xi2 = radical_inverse(static_cast<uint32_t>(i));
    const double cos_theta = std::sqrt((1.0 - xi1) / (1.0 + (alpha * alpha - 1.0) * xi1));
    const double sin_theta = std::sqrt(1.0 - cos_theta * cos_theta), phi = 2.0 * kPi * xi2;
    const glm::dvec3 h(sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta);
    const double v_dot_h = glm::dot(v, h);
    const glm::dvec3 l = 2.0 * v_dot_h * h - v;
    if (l.z <= 0.0 || v_dot_h <= 0.0) continue;
    // f n.l / pdf(l) with pdf(l) = D n.h / (4 v.h): 4 V n.l v.h / n.h (D cancels).
    const double weight = 4.0 * visibility(l.z, n_dot_v, alpha) * l.z * v_dot_h / h.z;
    const double fc = std::pow(1.0 - v_dot_h, 5.0);
    a += (1.0 - fc) * weight;
    b += fc * weight;
  }
  return {static_cast<float>(a / samples), static_cast<float>(b / samples)};
}

std::vector<glm::vec2> brdf_lut(int size, int samples) {
  std::vector<glm::vec2> table(static_cast<size_t>(size) * size);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i)
      table[static_cast<size_t>(j) * size + i] = brdf_dfg((i + 0.5f) / size, (j + 0.5f) / size, samples);
  return table;
}

const std::vector<glm::vec2>& shared_brdf_lut() {
  // 2048 samples: at grazing n.v the Hammersley estimate converges slowly (512 leave 0.013 of A).
  static const std::vector<glm::vec2> table = brdf_lut(kBrdfLutSize, 2048);
  return table;
}

}  // namespace glskin::gpu
