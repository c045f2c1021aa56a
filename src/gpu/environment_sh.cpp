// Spherical harmonics of the diffuse irradiance (Ramamoorthi & Hanrahan 2001, "An Efficient
// Representation for Irradiance Environment Maps").
#include "gpu/environment.hpp"

#include <cmath>

namespace glskin::gpu {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The real SH basis of bands 0..2, the order of Sh9.
std::array<double, 9> basis(glm::dvec3 n) {
  return {0.282094791773878,
          0.488602511902920 * n.y,
          0.488602511902920 * n.z,
          0.488602511902920 * n.x,
          1.092548430592079 * n.x * n.y,
          1.092548430592079 * n.y * n.z,
          0.315391565252520 * (3.0 * n.z * n.z - 1.0),
          1.092548430592079 * n.x * n.z,
          0.546274215296040 * (n.x * n.x - n.y * n.y)};
}

// The clamped cosine's SH convolution weights A_l (eq. 8): pi, 2pi/3, pi/4.
constexpr double kBand[9] = {kPi,     2 * kPi / 3, 2 * kPi / 3, 2 * kPi / 3, kPi / 4,
                             kPi / 4, kPi / 4,     kPi / 4,     kPi / 4};

}  // namespace

Sh9 project_sh9(const EquirectImage& radiance) {
  std::array<glm::dvec3, 9> sum{};
  const double d_phi = 2 * kPi / radiance.width, d_theta = kPi / radiance.height;
  for (int y = 0; y < radiance.height; ++y) {
    const double theta = (y + 0.5) * d_theta;
    const double solid_angle = d_phi * d_theta * std::sin(theta);  // of this row's texels
    for (int x = 0; x < radiance.width; ++x) {
      const glm::dvec3 n = equirect_direction((x + 0.5f) / radiance.width, (y + 0.5f) / radiance.height);
      const std::array<double, 9> b = basis(n);
      const glm::dvec3 l = glm::dvec3(radiance.at(x, y)) * solid_angle;
      for (int i = 0; i < 9; ++i) sum[i] += l * b[i];
    }
  }
  Sh9 out;
  for (int i = 0; i < 9; ++i) out[i] = glm::vec3(sum[i]);
  return out;
}

glm::vec3 sh9_irradiance(const Sh9& sh, glm::vec3 n) {
  const std::array<double, 9> b = basis(glm::dvec3(n));
  glm::dvec3 e(0.0);
  for (int i = 0; i < 9; ++i) e += glm::dvec3(sh[i]) * (kBand[i] * b[i]);
  return glm::vec3(e);
}

}  // namespace glskin::gpu
