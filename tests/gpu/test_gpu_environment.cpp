// Image-based lighting's CPU side against analytic or independently computed values: the SH irradiance
// of a constant and of a clamped-cosine sky (Ramamoorthi & Hanrahan's band-limited values, worked out by
// hand below), the split-sum BRDF table against a brute-force quadrature over the hemisphere, the
// prefilter's energy on a constant map, and the RGBE reader (flat, run-length encoded, malformed).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "gpu/environment.hpp"
#include "image/hdr_io.hpp"

namespace glskin::gpu {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Environment, EquirectMappingRoundTrips) {
  for (glm::vec3 d : {glm::vec3(0, 0, -1), glm::vec3(1, 0, 0), glm::vec3(0.3f, 0.8f, 0.52f),
                      glm::vec3(-0.6f, -0.7f, 0.39f)}) {
    d = glm::normalize(d);
    const glm::vec2 uv = equirect_uv(d);
    const glm::vec3 back = equirect_direction(uv.x, uv.y);
    EXPECT_NEAR(glm::distance(back, d), 0.0f, 1e-5f);
  }
  EXPECT_NEAR(equirect_uv({0, 0, -1}).x, 0.5f, 1e-6f);  // the map's centre looks down -Z
  EXPECT_NEAR(equirect_uv({0, 1, 0}).y, 0.0f, 1e-6f);   // row 0 is straight up
}

TEST(Environment, ShOfAConstantGivesPiTimesItsRadiance) {
  // E(n) = integral of L cos over the hemisphere = pi L, whatever n.
  const Sh9 sh = project_sh9(constant_environment(glm::vec3(0.7f, 0.2f, 1.5f), 256));
  for (glm::vec3 n : {glm::vec3(0, 1, 0), glm::vec3(0, -1, 0), glm::vec3(1, 0, 0), glm::vec3(0, 0, 1),
                      glm::normalize(glm::vec3(1, -2, 3))}) {
    const glm::vec3 e = sh9_irradiance(sh, n);
    EXPECT_NEAR(e.r, kPi * 0.7, 2e-3);
    EXPECT_NEAR(e.g, kPi * 0.2, 2e-3);
    EXPECT_NEAR(e.b, kPi * 1.5, 2e-3);
  }
  // Band 0 only: the constant's projection is L x 2 sqrt(pi) (Y00 = 1 / (2 sqrt(pi)), 4 pi of solid angle).
  EXPECT_NEAR(sh[0].r, 0.7 * 2 * std::sqrt(kPi), 2e-3);
  for (int i = 1; i < 9; ++i) EXPECT_NEAR(sh[i].r, 0.0f, 1e-3f) << i;
}

TEST(Environment, ShOfAClampedCosineSkyGivesTheBandLimitedIrradiance) {
  // L(w) = max(0, w.y). Its zonal SH coefficients about +Y: L_0 = sqrt(pi) / 2, L_1 = sqrt(pi / 3),
  // L_2 = sqrt(5 pi) / 8; E = sum A_l L_l Y_l0: at +Y pi/4 + pi/3 + 5 pi/64 = 2.0780 (the exact 2 pi / 3
  // = 2.0944 less band 4 and up); at -Y pi/4 - pi/3 + 5 pi/64 = -0.0164 (the ringing of 9 terms); at +X
  // pi/4 - 5 pi/128 = 0.6627.
  EquirectImage sky = constant_environment(glm::vec3(0.0f), 512);
  for (int y = 0; y < sky.height; ++y)
    for (int x = 0; x < sky.width; ++x) {
      const glm::vec3 d = equirect_direction((x + 0.5f) / sky.width, (y + 0.5f) / sky.height);
      sky.pixels[static_cast<size_t>(y) * sky.width + x] = glm::vec3(std::max(0.0f, d.y));
    }
  const Sh9 sh = project_sh9(sky);
  EXPECT_NEAR(sh9_irradiance(sh, {0, 1, 0}).r, kPi / 4 + kPi / 3 + 5 * kPi / 64, 2e-3);
  EXPECT_NEAR(sh9_irradiance(sh, {0, -1, 0}).r, kPi / 4 - kPi / 3 + 5 * kPi / 64, 2e-3);
  EXPECT_NEAR(sh9_irradiance(sh, {1, 0, 0}).r, kPi / 4 - 5 * kPi / 128, 2e-3);
  EXPECT_NEAR(sh9_irradiance(sh, {0, 0, -1}).r, kPi / 4 - 5 * kPi / 128, 2e-3);
}

// (A, B) by brute force: a midpoint rule over the hemisphere of l, with the glTF specular lobe
// D V n.l and Schlick's weight (1 - v.h)^5, written here from Appendix B, not shared with the library.
glm::dvec2 dfg_by_quadrature(double n_dot_v, double roughness) {
  const double alpha = roughness * roughness, a2 = alpha * alpha;
  const glm::dvec3 v(std::sqrt(1 - n_dot_v * n_dot_v), 0, n_dot_v);
  const int nt = 900, np = 900;
  double a = 0, b = 0;
  for (int i = 0; i < nt; ++i) {
    const double theta = (i + 0.5) * (kPi / 2) / nt;
    const double st = std::sin(theta), ct = std::cos(theta);
    for (int j = 0; j < np; ++j) {
      const double phi = (j + 0.5) * kPi / np;  // symmetric in phi: integrate [0, pi], double it
      const glm::dvec3 l(st * std::cos(phi), st * std::sin(phi), ct);
      const glm::dvec3 h = glm::normalize(l + v);
      const double f = h.z * h.z * (a2 - 1) + 1;
      const double d = a2 / (kPi * f * f);
      const double vis = 0.5 / (ct * std::sqrt(n_dot_v * n_dot_v * (1 - a2) + a2) +
                                n_dot_v * std::sqrt(ct * ct * (1 - a2) + a2));
      const double w = d * vis * ct * st * (kPi / 2 / nt) * (kPi / np) * 2;
      const double fc = std::pow(1 - glm::dot(v, h), 5.0);
      a += (1 - fc) * w;
      b += fc * w;
    }
  }
  return {a, b};
}

TEST(Environment, BrdfTableMatchesQuadratureOverTheHemisphere) {
  struct Point {
    double n_dot_v, roughness;
  };
  for (Point p : {Point{0.2, 0.5}, Point{0.5, 0.5}, Point{0.9, 0.5}, Point{0.5, 1.0}, Point{0.9, 0.8},
                  Point{0.35, 0.35}}) {
    const glm::dvec2 want = dfg_by_quadrature(p.n_dot_v, p.roughness);
    const glm::vec2 got = brdf_dfg(static_cast<float>(p.n_dot_v), static_cast<float>(p.roughness), 4096);
    EXPECT_NEAR(got.x, want.x, 4e-3) << p.n_dot_v << " " << p.roughness;
    EXPECT_NEAR(got.y, want.y, 4e-3) << p.n_dot_v << " " << p.roughness;
  }
  // The table the shader reads: texel (i, j) sits at ((i + 0.5) / 32, (j + 0.5) / 32).
  const std::vector<glm::vec2>& lut = shared_brdf_lut();
  for (auto [i, j] : {std::pair{5, 20}, std::pair{16, 16}, std::pair{28, 30}}) {
    const glm::dvec2 want = dfg_by_quadrature((i + 0.5) / kBrdfLutSize, (j + 0.5) / kBrdfLutSize);
    const glm::vec2 got = lut[static_cast<size_t>(j) * kBrdfLutSize + i];
    EXPECT_NEAR(got.x, want.x, 6e-3) << i << " " << j;
    EXPECT_NEAR(got.y, want.y, 6e-3) << i << " " << j;
  }
}

TEST(Environment, PrefilteringAConstantKeepsItAtEveryLevel) {
  // Each level is a normalized weighted mean of the map: a constant stays itself (no energy lost or made).
  const PrefilteredEnvironment env = prefilter_environment(constant_environment(glm::vec3(0.4f), 1024), "c");
  ASSERT_EQ(env.specular.size(), static_cast<size_t>(kSpecularLevels));
  for (int level = 0; level < kSpecularLevels; ++level) {
    const EquirectImage& image = env.specular[static_cast<size_t>(level)];
    EXPECT_EQ(image.width, kSpecularBaseWidth >> level);
    EXPECT_EQ(image.height, (kSpecularBaseWidth >> level) / 2);
    for (const glm::vec3& c : image.pixels) ASSERT_NEAR(c.g, 0.4f, 1e-4f) << level;
  }
  for (const glm::vec3& c : env.irradiance.pixels) ASSERT_NEAR(c.g, 0.4f, 1e-3f);  // E / pi
}

TEST(Environment, PrefilteringBlursABrightSpotMoreAtHigherRoughness) {
  // One bright texel band at the horizon: the rougher the level, the lower and wider its peak.
  EquirectImage map = constant_environment(glm::vec3(0.0f), 256);
  for (int x = 120; x < 136; ++x) map.pixels[static_cast<size_t>(64) * 256 + x] = glm::vec3(100.0f);
  const PrefilteredEnvironment env = prefilter_environment(map, "spot");
  float last_peak = 1e9f;
  for (int level = 1; level < kSpecularLevels; ++level) {
    const EquirectImage& image = env.specular[static_cast<size_t>(level)];
    const float peak = sample_bilinear(image, 0.5f, 0.5f).r;
    EXPECT_LT(peak, last_peak) << level;
    EXPECT_GT(peak, 0.0f) << level;
    last_peak = peak;
  }
}

std::vector<uint8_t> hdr_bytes(const std::string& header, const std::vector<uint8_t>& pixels) {
  std::vector<uint8_t> bytes(header.begin(), header.end());
  bytes.insert(bytes.end(), pixels.begin(), pixels.end());
  return bytes;
}

TEST(Environment, HdrReaderDecodesFlatAndRunLengthScanlines) {
  // 16 x 8, flat: (128, 128, 128, 127) = 128 x 2^(127 - 136) = 0.25.
  std::vector<uint8_t> flat;
  for (int i = 0; i < 16 * 8; ++i) flat.insert(flat.end(), {128, 128, 128, 127});
  const std::string header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 8 +X 16\n";
  image::HdrImage image;
  ASSERT_EQ(image::decode_equirect_hdr(hdr_bytes(header, flat), image), "");
  ASSERT_EQ(image.width, 16);
  ASSERT_EQ(image.height, 8);
  EXPECT_EQ(image.rgb[0], 0.25f);
  EXPECT_EQ(image.rgb.back(), 0.25f);
  // Run-length encoded: per scanline (2, 2, 0, 16), then per plane: R a run of 16 x 64, G literals
  // 0..15, B a run of 8 x 0 and 8 literal 200s, E a run of 16 x 129 (2^-7).
  std::vector<uint8_t> rle;
  for (int y = 0; y < 8; ++y) {
    rle.insert(rle.end(), {2, 2, 0, 16, 128 + 16, 64, 16});
    for (uint8_t g = 0; g < 16; ++g) rle.push_back(g);
    rle.insert(rle.end(), {128 + 8, 0, 8, 200, 200, 200, 200, 200, 200, 200, 200, 128 + 16, 129});
  }
  ASSERT_EQ(image::decode_equirect_hdr(hdr_bytes(header, rle), image), "");
  const float s = std::ldexp(1.0f, 129 - 136);
  EXPECT_EQ(image.rgb[3 * 5 + 0], 64 * s);
  EXPECT_EQ(image.rgb[3 * 5 + 1], 5 * s);
  EXPECT_EQ(image.rgb[3 * 5 + 2], 0.0f);
  EXPECT_EQ(image.rgb[3 * 12 + 2], 200 * s);
}

TEST(Environment, HdrReaderRefusesMalformedFilesWithAReason) {
  const std::string header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 8 +X 16\n";
  std::vector<uint8_t> flat(16 * 8 * 4, 100);
  image::HdrImage image;
  const auto error = [&](const std::string& h, std::vector<uint8_t> pixels) {
    return image::decode_equirect_hdr(hdr_bytes(h, pixels), image);
  };
  EXPECT_NE(error("P6\n", {}).find("not a Radiance HDR"), std::string::npos);
  EXPECT_NE(error(header, std::vector<uint8_t>(flat.begin(), flat.end() - 5)).find("truncated"),
            std::string::npos);
  EXPECT_NE(error("#?RADIANCE\nFORMAT=32-bit_rle_xyze\n\n-Y 8 +X 16\n", flat).find("xyze"),
            std::string::npos);
  EXPECT_NE(error("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 8 +X 8\n", flat).find("twice as wide"),
            std::string::npos);
  EXPECT_NE(error("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n+X 16 -Y 8\n", flat).find("resolution"),
            std::string::npos);
  // A header asking for 4096 x 2048 in a file of a few bytes is refused before anything is allocated.
  EXPECT_NE(error("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2048 +X 4096\n", flat).find("too short"),
            std::string::npos);
  EXPECT_NE(error("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 4096 +X 8192\n", flat).find("larger than"),
            std::string::npos);
  // A run past the end of its scanline.
  std::vector<uint8_t> rle = {2, 2, 0, 16, 128 + 17, 1};
  EXPECT_NE(error(header, rle).find("passes the end"), std::string::npos);
}

}  // namespace
}  // namespace glskin::gpu
