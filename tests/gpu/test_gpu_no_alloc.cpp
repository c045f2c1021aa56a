// The per-frame path allocates nothing after warm-up (DESIGN.md): palette upload, draw, overlay and
// read-back, counted by replacing the global operator new in this test binary
// (tests/support/count_allocations.hpp).
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "../support/count_allocations.hpp"
#include "gpu/debug_lines.hpp"
#include "gpu/environment.hpp"
#include "gpu/ground.hpp"
#include "gpu/renderer.hpp"
#include "gpu_test_util.hpp"

using glskin_test::g_allocations;

namespace glskin::gpu {
namespace {

TEST(GpuNoAlloc, FramesAfterWarmUpAllocateNothing) {
  test::Gpu& g = test::gpu();
  ASSERT_EQ(g.error, "");
  const scene::Asset asset = test::two_joint_tube();
  anim::Pose pose = test::bent_pose(asset, 10.0f);
  const anim::Pose bent = pose;
  const anim::Pose other = test::bent_pose(asset, 60.0f);
  Renderer renderer(g.gl);
  ASSERT_EQ(renderer.upload(asset), "");
  DebugLines lines(g.gl);
  RenderOptions options;
  options.width = 80;
  options.height = 60;
  const Camera camera = frame_bounds({-1, 0, -0.3f}, {0.3f, 2, 0.3f}, 80.0f / 60.0f);
  const glm::mat4 view_projection = camera.projection(80.0f / 60.0f) * camera.view();
  std::vector<uint8_t> image;

  auto frame = [&](int i) {
    // What an evaluator does each frame: overwrite the pose in place, here alternating two bends.
    const anim::Pose& from = (i % 2 == 0) ? other : bent;
    pose.world[2] = from.world[2];
    pose.palettes[0][1] = from.palettes[0][1];
    EXPECT_TRUE(renderer.draw(asset, 0, pose, camera, options).empty());
    lines.clear();
    lines.add_line(glm::vec3(pose.world[1][3]), glm::vec3(pose.world[2][3]), {0, 1, 0});
    lines.add_point(glm::vec3(pose.world[2][3]), {1, 1, 0});
    EXPECT_TRUE(lines.draw(view_projection, true).empty());
    renderer.framebuffer().read_rgba(image);
  };
  for (int i = 0; i < 3; ++i) frame(i);  // warm-up: shaders, buffers, vectors

  const size_t before = g_allocations;
  for (int i = 0; i < 5; ++i) frame(i);
  EXPECT_EQ(g_allocations - before, 0u);
  EXPECT_EQ(image.size(), static_cast<size_t>(80 * 60 * 4));

  // The counter works: a frame that grows the overlay must allocate.
  const size_t before_growth = g_allocations;
  for (int i = 0; i < 64; ++i) lines.add_point({0, 0, 0}, {1, 0, 0});
  EXPECT_GT(g_allocations - before_growth, 0u);
}

TEST(GpuNoAlloc, GroundFramesAfterWarmUpAllocateNothing) {
  // The ground's shadow pass, the model and the grid (Ground::draw_frame), as `render --ground on` and the
  // viewer draw each frame.
  test::Gpu& g = test::gpu();
  ASSERT_EQ(g.error, "");
  const scene::Asset asset = test::two_joint_tube();
  anim::Pose pose = test::bent_pose(asset, 10.0f);
  const anim::Pose bent = pose;
  const anim::Pose other = test::bent_pose(asset, 60.0f);
  Renderer renderer(g.gl);
  ASSERT_EQ(renderer.upload(asset), "");
  Ground ground(g.gl);
  RenderOptions options;
  options.width = 80;
  options.height = 60;
  const GroundOptions place = ground_for_bounds({-1, 0, -0.3f}, {0.3f, 2, 0.3f});
  const Camera camera = frame_bounds({-1, 0, -0.3f}, {0.3f, 2, 0.3f}, 80.0f / 60.0f);
  std::vector<uint8_t> image;
  auto frame = [&](int i) {
    const anim::Pose& from = (i % 2 == 0) ? other : bent;
    pose.world[2] = from.world[2];
    pose.palettes[0][1] = from.palettes[0][1];
    EXPECT_EQ(ground.draw_frame(renderer, asset, 0, pose, camera, options, place), "");
    renderer.framebuffer().read_rgba(image);
  };
  for (int i = 0; i < 3; ++i) frame(i);
  const size_t before = g_allocations;
  for (int i = 0; i < 5; ++i) frame(i);
  EXPECT_EQ(g_allocations - before, 0u);
}

}  // namespace
// With image-based lighting: the environment's textures are uploaded on the first frame only (the same
// shared environment every frame), so frames after warm-up still allocate nothing.
TEST(GpuNoAlloc, FramesWithAnEnvironmentAllocateNothingAfterWarmUp) {
  test::Gpu& g = test::gpu();
  ASSERT_EQ(g.error, "");
  const scene::Asset asset = test::two_joint_tube();
  anim::Pose pose = test::bent_pose(asset, 10.0f);
  const anim::Pose other = test::bent_pose(asset, 60.0f);
  Renderer renderer(g.gl);
  ASSERT_EQ(renderer.upload(asset), "");
  RenderOptions options;
  options.width = 80;
  options.height = 60;
  options.shading.environment =
      std::make_shared<PrefilteredEnvironment>(prefilter_environment(make_studio_environment(128), "studio"));
  const Camera camera = frame_bounds({-1, 0, -0.3f}, {0.3f, 2, 0.3f}, 80.0f / 60.0f);
  std::vector<uint8_t> image;
  const anim::Pose bent = test::bent_pose(asset, 10.0f);
  auto frame_in_place = [&](int i) {
    pose.palettes[0][1] = (i % 2 == 0 ? other : bent).palettes[0][1];
    EXPECT_TRUE(renderer.draw(asset, 0, pose, camera, options).empty());
    renderer.framebuffer().read_rgba(image);
  };
  for (int i = 0; i < 3; ++i) frame_in_place(i);  // warm-up: shaders, the environment's textures, vectors
  const size_t before = g_allocations;
  for (int i = 0; i < 5; ++i) frame_in_place(i);
  EXPECT_EQ(g_allocations - before, 0u);
}

}  // namespace glskin::gpu
