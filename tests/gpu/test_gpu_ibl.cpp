// Image-based lighting on a real context, against analytic values. The white furnace: under a constant
// environment L, a white surface reflects exactly L whatever its roughness, metalness or view angle
// (the Sample Viewer's split sum with its multiple-scattering term is energy-conserving and -preserving
// for albedo 1: a white metal's F0 = 1 makes single + multiple scattering 1; a white dielectric mixes its
// diffuse L and specular L by its Fresnel). The constant map goes through the RGBE reader, the prefilter,
// the SH and the shader, with tone mapping none.
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "gpu/environment.hpp"
#include "gpu/renderer.hpp"
#include "gpu_test_util.hpp"
#include "image/hdr_io.hpp"

namespace glskin::gpu {
namespace {

constexpr int kSize = 65;  // odd: pixel 32 is centred on the view axis

Camera front_camera() {
  Camera camera;
  camera.eye = {0, 0, 3};
  camera.target = {0, 0, 0};
  camera.fov_y_degrees = 45.0f;
  camera.z_near = 0.1f;
  camera.z_far = 10.0f;
  return camera;
}

// A 64 x 32 Radiance file of one RGBE value, (128, 128, 128, 127) = 0.25, decoded and prefiltered.
std::shared_ptr<const PrefilteredEnvironment> quarter_furnace() {
  std::string header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 32 +X 64\n";
  std::vector<uint8_t> bytes(header.begin(), header.end());
  for (int i = 0; i < 64 * 32; ++i) bytes.insert(bytes.end(), {128, 128, 128, 127});
  image::HdrImage hdr;
  EXPECT_EQ(image::decode_equirect_hdr(bytes, hdr), "");
  EquirectImage map;
  map.width = hdr.width;
  map.height = hdr.height;
  for (size_t i = 0; i < hdr.rgb.size(); i += 3)
    map.pixels.emplace_back(hdr.rgb[i], hdr.rgb[i + 1], hdr.rgb[i + 2]);
  return std::make_shared<PrefilteredEnvironment>(prefilter_environment(map, "furnace"));
}

RenderOptions environment_only(std::shared_ptr<const PrefilteredEnvironment> env) {
  RenderOptions o;
  o.width = kSize;
  o.height = kSize;
  o.background = 0x000000;
  o.shading.lights.clear();
  o.shading.default_key_light = false;
  o.shading.ambient = 0.0f;
  o.shading.environment = std::move(env);
  return o;
}

scene::Material material(glm::vec3 base, float metallic, float roughness) {
  scene::Material m;
  m.base_color_factor = glm::vec4(base, 1.0f);
  m.metallic_factor = metallic;
  m.roughness_factor = roughness;
  return m;
}

class GpuIbl : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_EQ(test::gpu().error, ""); }
  // The centre pixel of a quad turned `degrees` about Y: there n.v = cos(degrees).
  test::Rgba centre(Renderer& renderer, const scene::Material& m, float degrees, const RenderOptions& o) {
    const scene::Asset asset = test::single_node_asset(test::quad(), m);
    const glm::mat4 world = glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::vec3(0, 1, 0));
    EXPECT_EQ(renderer.upload(asset), "");
    EXPECT_EQ(renderer.draw(asset, 0, test::pose_with_world(asset, world), front_camera(), o), "");
    std::vector<uint8_t> image;
    renderer.framebuffer().read_rgba(image);
    return test::pixel(image, kSize, kSize / 2, kSize / 2);
  }
};

TEST_F(GpuIbl, WhiteFurnaceReflectsTheEnvironmentExactly) {
  const RenderOptions o = environment_only(quarter_furnace());
  const int want = test::srgb_byte(0.25f);  // 137
  Renderer renderer(test::gpu().gl);        // one renderer: the environment is uploaded once
  for (float metallic : {0.0f, 1.0f})
    for (float roughness : {0.2f, 0.5f, 1.0f})
      for (float degrees : {0.0f, 50.0f, 75.0f}) {
        const test::Rgba got = centre(renderer, material(glm::vec3(1.0f), metallic, roughness), degrees, o);
        // +-1: the BRDF table is stored as 16-bit floats.
        EXPECT_NEAR(got.r, want, 1) << "metallic " << metallic << " roughness " << roughness << " at "
                                    << degrees;
        EXPECT_NEAR(got.g, want, 1);
        EXPECT_NEAR(got.b, want, 1);
      }
}

TEST_F(GpuIbl, BlackDielectricShowsOnlyItsFresnelWeightedSpecular) {
  // Base colour 0, roughness 1, head on (n.v = 1, Schlick's weight 0): L x (F0 A + B) plus the
  // multiple-scattering term with F0 = 0.04, E_ms = 1 - (A + B), F_avg = F0 + (1 - F0) / 21 (Fdez-Aguera
  // 2019), (A, B) the table's corner texel (n.v = roughness = 31.5 / 32, which the shader's clamped
  // lookup at (1, 1) reads).
  const glm::vec2 ab = shared_brdf_lut()[kBrdfLutSize * kBrdfLutSize - 1];
  const float fss = 0.04f * ab.x + ab.y, ems = 1.0f - (ab.x + ab.y), favg = 0.04f + 0.96f / 21.0f;
  const float want = 0.25f * (fss + ems * fss * favg / (1.0f - favg * ems));
  Renderer renderer(test::gpu().gl);
  const test::Rgba got =
      centre(renderer, material(glm::vec3(0.0f), 0.0f, 1.0f), 0.0f, environment_only(quarter_furnace()));
  EXPECT_NEAR(got.r, test::srgb_byte(want), 1) << want;
  // And the environment really is what lights it: with none the quad is black.
  RenderOptions none = environment_only(nullptr);
  EXPECT_EQ(centre(renderer, material(glm::vec3(0.0f), 0.0f, 1.0f), 0.0f, none).r, 0);
}

}  // namespace
}  // namespace glskin::gpu
