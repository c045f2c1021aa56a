// GPU skinning (skin.vert, read back through transform feedback) against the CPU reference
// (skin::skin_primitive) on the bundled tentacle at several times of both clips, on EGL and OSMesa.
#include "anim/evaluator.hpp"
#include "context/context.hpp"
#include "gltf/load.hpp"
#include "gpu/gl_api.hpp"
#include "gpu/skin_capture.hpp"
#include "skin/lbs.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

using namespace glskin;

// Both sides compute Σ w·(M·v) in float; the GPU may fuse and reorder. The tentacle is 4 units tall,
// so 2e-5 is about 8 float ulps at that size: a wrong weight, joint or matrix is off by far more.
constexpr float kTolerance = 2e-5f;

void check_backend(context::Backend backend) {
  scene::Asset asset;
  ASSERT_EQ(gltf::load(GLSKIN_SOURCE_DIR "/assets/tentacle.gltf", asset), "");
  std::string error;
  auto ctx = context::create_headless(backend, &error);
  ASSERT_TRUE(ctx) << error;
  gpu::GlApi gl;
  ASSERT_EQ(gpu::load_gl_api(gl, ctx->proc_loader()), "");

  const int skinned_node = 2;  // "TentacleSkin" (tools/make_tentacle.cpp)
  const scene::Node& node = asset.nodes[skinned_node];
  ASSERT_EQ(node.skin, 0);
  const scene::Primitive& prim = asset.meshes[node.mesh].primitives[0];

  anim::Evaluator evaluator(asset);
  std::vector<glm::vec3> cpu, gpu_positions;
  float worst = 0.0f, largest_motion = 0.0f;
  for (int animation = 0; animation < 2; ++animation)
    for (float t : {0.0f, 0.37f, 1.0f, 1.5f, 1.93f}) {
      const anim::Pose& pose = evaluator.evaluate(animation, t);
      skin::skin_primitive(prim, pose.palettes[0], pose.morph_weights[skinned_node], cpu, nullptr);
      ASSERT_EQ(gpu::capture_skinned_positions(gl, prim, pose.palettes[0], gpu_positions), "");
      ASSERT_EQ(cpu.size(), prim.positions.size());
      ASSERT_EQ(gpu_positions.size(), cpu.size());
      for (size_t v = 0; v < cpu.size(); ++v) {
        const float d = glm::length(cpu[v] - gpu_positions[v]);
        worst = std::max(worst, d);
        largest_motion = std::max(largest_motion, glm::length(cpu[v] - prim.positions[v]));
        ASSERT_LT(d, kTolerance) << "vertex " << v << " animation " << animation << " t " << t;
      }
    }
  // The comparison means something only if the clips really move the skin.
  EXPECT_GT(largest_motion, 0.5f);
  std::printf("%s: max |cpu - gpu| = %.3g over %zu vertices x 10 poses\n", ctx->backend_name().c_str(), worst,
              prim.positions.size());
}

TEST(CpuGpuSkinning, TentacleOnEgl) {
  check_backend(context::Backend::Egl);
}
TEST(CpuGpuSkinning, TentacleOnOsMesa) {
  check_backend(context::Backend::OsMesa);
}

}  // namespace
