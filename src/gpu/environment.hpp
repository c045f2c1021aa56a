// Image-based lighting data, CPU side and GL-free: an equirectangular radiance map, the built-in studio
// environment, and what the fragment shader reads from it, computed once per environment: a GGX-prefiltered
// mip chain for the specular term (roughness r at mip level r x (levels - 1), as the Khronos glTF Sample
// Viewer), the diffuse irradiance from 9 spherical-harmonic coefficients (Ramamoorthi & Hanrahan 2001) baked
// into a small map, and the split-sum BRDF lookup table (Karis 2013), shared by every environment.
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <string>
#include <vector>

namespace glskin::gpu {

// Linear radiance, row 0 at the top (+Y). Direction <-> texel: u = atan(x, -z) / 2pi + 0.5 (u = 0.5 looks
// down -Z), v = acos(y) / pi; the same mapping as shaders/ibl.glsl.
struct EquirectImage {
  int width = 0;
  int height = 0;
  std::vector<glm::vec3> pixels;  // width x height
  glm::vec3 at(int x, int y) const { return pixels[static_cast<size_t>(y) * width + x]; }
};

glm::vec3 equirect_direction(float u, float v);  // u, v in [0, 1]
glm::vec2 equirect_uv(glm::vec3 direction);      // direction normalized

// Bilinear lookup at (u, v) in [0, 1]: u wraps, v clamps.
glm::vec3 sample_bilinear(const EquirectImage& image, float u, float v);

// The built-in neutral studio: a grey room (dark floor, brighter ceiling) with three soft-edged
// rectangular softboxes (key upper left front, a strip rim light behind on the right, a panel above),
// no colour. width x width/2.
EquirectImage make_studio_environment(int width = 512);
EquirectImage constant_environment(glm::vec3 radiance, int width = 64);

// Projection on the real spherical harmonics of bands 0..2 (order: Y00, Y1-1, Y10, Y11, Y2-2, Y2-1, Y20,
// Y21, Y22 with Y1-1 ~ y, Y10 ~ z, Y11 ~ x), each texel weighted by its solid angle.
using Sh9 = std::array<glm::vec3, 9>;
Sh9 project_sh9(const EquirectImage& radiance);
// Irradiance E(n) = sum_l A_l L_lm Y_lm(n), A = (pi, 2pi/3, pi/4) (Ramamoorthi & Hanrahan 2001, eq. 8).
glm::vec3 sh9_irradiance(const Sh9& radiance_sh, glm::vec3 n);

// Split-sum DFG term of the glTF BRDF's specular lobe, for n.v and perceptual roughness r (alpha = r^2):
// (A, B) with  integral f_spec n.l dl = F0 A + B  for Schlick's F (Karis 2013), GGX D and the
// height-correlated Smith V of shaders/mesh.frag, by `samples` GGX-importance samples (Hammersley).
glm::vec2 brdf_dfg(float n_dot_v, float roughness, int samples);
// size x size table, texel (i, j) at n.v = (i + 0.5) / size, roughness = (j + 0.5) / size, row j.
std::vector<glm::vec2> brdf_lut(int size, int samples);
constexpr int kBrdfLutSize = 32;
// The table of kBrdfLutSize, computed once per process.
const std::vector<glm::vec2>& shared_brdf_lut();

struct PrefilteredEnvironment {
  std::string name;                     // "studio" or the file
  std::vector<EquirectImage> specular;  // mip chain: level i prefiltered for roughness i / (levels - 1)
  Sh9 radiance_sh{};                    // project_sh9 of the map
  // E(n) / pi from radiance_sh (sh9_irradiance / pi) at each texel's direction, kIrradianceWidth wide:
  // the shader reads it with one bilinear fetch, cheaper on llvmpipe than 9 SH terms per fragment.
  EquirectImage irradiance;
  double prefilter_seconds = 0.0;  // the prefiltering's wall time (--timings)
  double load_seconds = 0.0;       // reading / generating the radiance map before it
};

constexpr int kSpecularBaseWidth = 256;  // level 0: 256 x 128
constexpr int kSpecularLevels = 6;       // 256 .. 8 wide, roughness 0, 0.2, .., 1
constexpr int kIrradianceWidth = 32;     // x 16

// Resamples `radiance` (any size) to the specular base, builds the GGX-prefiltered chain and the SH.
PrefilteredEnvironment prefilter_environment(const EquirectImage& radiance, std::string name);

}  // namespace glskin::gpu
