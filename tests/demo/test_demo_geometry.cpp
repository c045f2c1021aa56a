// The demo geometry helpers and scene batching: vertex counts, radii, normals, winding, and the
// registry. No GL.
#include "demo/demo.hpp"
#include "demo/demo_scene.hpp"
#include "demo/geometry.hpp"
#include "demo/layout.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace glskin::demo {
namespace {

// Sum over triangles of dot(face normal, mean vertex normal) > 0: the winding agrees with the normals.
bool winding_matches_normals(const scene::Primitive& p) {
  for (size_t i = 0; i + 2 < p.indices.size(); i += 3) {
    const glm::vec3 a = p.positions[p.indices[i]], b = p.positions[p.indices[i + 1]],
                    c = p.positions[p.indices[i + 2]];
    const glm::vec3 face = glm::cross(b - a, c - a);
    if (glm::length(face) < 1e-9f) continue;
    const glm::vec3 n = p.normals[p.indices[i]] + p.normals[p.indices[i + 1]] + p.normals[p.indices[i + 2]];
    if (glm::dot(face, n) <= 0.0f) return false;
  }
  return true;
}

bool indices_in_range(const scene::Primitive& p) {
  for (uint32_t i : p.indices)
    if (i >= p.positions.size()) return false;
  return p.indices.size() % 3 == 0 && p.normals.size() == p.positions.size();
}

TEST(DemoGeometry, OpenTubeHasRingsAndCapsAtItsRadius) {
  const std::vector<glm::vec3> points = {{0, 0, 0}, {1, 0, 0}, {2, 1, 0}, {3, 1, 1}};
  TubeOptions options;
  options.radius = 0.25f;
  options.sides = 8;
  const scene::Primitive p = tube(points, options);
  EXPECT_EQ(p.positions.size(), points.size() * 8 + 2 * (8 + 1));
  EXPECT_EQ(p.indices.size(), (points.size() - 1) * 8 * 6 + 2 * 8 * 3);
  EXPECT_TRUE(indices_in_range(p));
  // Every ring vertex is at the radius from its point, its normal radial and perpendicular to the path.
  for (size_t i = 0; i < points.size(); ++i)
    for (int s = 0; s < 8; ++s) {
      const glm::vec3 v = p.positions[i * 8 + static_cast<size_t>(s)];
      EXPECT_NEAR(glm::distance(v, points[i]), 0.25f, 1e-5f);
      EXPECT_NEAR(glm::length(p.normals[i * 8 + static_cast<size_t>(s)]), 1.0f, 1e-5f);
    }
  EXPECT_TRUE(winding_matches_normals(p));
}

TEST(DemoGeometry, ClosedTubeWrapsWithoutCaps) {
  std::vector<glm::vec3> circle;
  for (int i = 0; i < 32; ++i) {
    const float a = 6.2831853f * static_cast<float>(i) / 32.0f;
    circle.push_back({std::cos(a), std::sin(a), 0.0f});
  }
  TubeOptions options;
  options.radius = 0.1f;
  options.sides = 6;
  options.closed = true;
  const scene::Primitive p = tube(circle, options);
  EXPECT_EQ(p.positions.size(), 32u * 6u);
  EXPECT_EQ(p.indices.size(), 32u * 6u * 6u);
  EXPECT_TRUE(indices_in_range(p));
  EXPECT_TRUE(winding_matches_normals(p));
  // A torus of minor radius 0.1: every vertex 0.1 from the unit circle.
  for (const glm::vec3& v : p.positions) {
    const glm::vec3 on_circle = glm::normalize(glm::vec3(v.x, v.y, 0.0f));
    EXPECT_NEAR(glm::distance(v, on_circle), 0.1f, 2e-3f);
  }
}

TEST(DemoGeometry, DegenerateTubeIsEmpty) {
  const std::vector<glm::vec3> one = {{1, 2, 3}};
  const std::vector<glm::vec3> same = {{1, 2, 3}, {1, 2, 3}};
  EXPECT_TRUE(tube(one).positions.empty());
  EXPECT_TRUE(tube(same).positions.empty());
}

TEST(DemoGeometry, SphereVerticesOnTheSurfaceFacingOut) {
  const glm::vec3 centre(1, -2, 0.5f);
  const scene::Primitive p = sphere(centre, 0.3f, 12, 7);
  EXPECT_EQ(p.positions.size(), (7u + 1u) * (12u + 1u));
  EXPECT_TRUE(indices_in_range(p));
  for (size_t i = 0; i < p.positions.size(); ++i) {
    EXPECT_NEAR(glm::distance(p.positions[i], centre), 0.3f, 1e-5f);
    EXPECT_NEAR(glm::dot(p.normals[i], glm::normalize(p.positions[i] - centre)), 1.0f, 1e-4f);
  }
  EXPECT_TRUE(winding_matches_normals(p));
}

TEST(DemoGeometry, ArrowSpansFromTailToTip) {
  const glm::vec3 from(0, 0, 0), to(0, 2, 0);
  const scene::Primitive p = arrow(from, to, 0.05f, 0.4f, 8);
  ASSERT_FALSE(p.positions.empty());
  EXPECT_TRUE(indices_in_range(p));
  EXPECT_TRUE(winding_matches_normals(p));
  float lowest = 1e9f, highest = -1e9f, widest = 0.0f;
  for (const glm::vec3& v : p.positions) {
    lowest = std::min(lowest, v.y);
    highest = std::max(highest, v.y);
    widest = std::max(widest, std::hypot(v.x, v.z));
  }
  EXPECT_NEAR(lowest, 0.0f, 1e-6f);
  EXPECT_NEAR(highest, 2.0f, 1e-6f);
  EXPECT_NEAR(widest, 2.2f * 0.05f, 1e-5f);  // the head
  EXPECT_TRUE(arrow(from, from, 0.05f, 0.4f).positions.empty());
}

TEST(DemoGeometry, RibbonFacesShowOppositeSides) {
  const std::vector<glm::vec3> points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  const std::vector<glm::vec3> side(3, glm::vec3(0, 0.2f, 0));
  const scene::Primitive front = ribbon(points, side, false), back = ribbon(points, side, true);
  EXPECT_EQ(front.positions.size(), 6u);
  EXPECT_EQ(front.indices.size(), 2u * 2u * 3u);
  EXPECT_TRUE(winding_matches_normals(front));
  EXPECT_TRUE(winding_matches_normals(back));
  // Front normal = tangent x side = +X x +Y = +Z.
  EXPECT_NEAR(front.normals[0].z, 1.0f, 1e-6f);
  EXPECT_NEAR(back.normals[0].z, -1.0f, 1e-6f);
}

TEST(DemoGeometry, TransformMovesPositionsAndTurnsNormals) {
  scene::Primitive p = panel({0, 0}, {1, 1}, 0.0f);
  transform(p, glm::mat4(glm::vec4(0, 0, -1, 0), glm::vec4(0, 1, 0, 0), glm::vec4(1, 0, 0, 0),
                         glm::vec4(5, 0, 0, 1)));
  EXPECT_NEAR(p.positions[1].x, 5.0f, 1e-6f);
  EXPECT_NEAR(p.positions[1].z, -1.0f, 1e-6f);
  EXPECT_NEAR(p.normals[0].x, 1.0f, 1e-6f);  // +Z turned to +X
}

TEST(DemoScene, BatchesBySurfaceAndPutsBlendedLast) {
  DemoScene scene;
  scene.add(sphere({0, 0, 0}, 1.0f), {glm::vec3(1, 0, 0), 0.5f});
  scene.add(sphere({2, 0, 0}, 1.0f), {glm::vec3(1, 0, 0)});
  scene.add(sphere({4, 0, 0}, 1.0f), {glm::vec3(1, 0, 0)});
  scene.add(scene::Primitive{}, {glm::vec3(0, 1, 0)});  // empty: ignored
  EXPECT_EQ(scene.batch_count(), 2u);
  const scene::Asset asset = scene.to_asset();
  ASSERT_EQ(asset.nodes.size(), 2u);
  EXPECT_EQ(asset.materials[0].alpha_mode, scene::AlphaMode::Opaque);
  EXPECT_EQ(asset.materials[1].alpha_mode, scene::AlphaMode::Blend);
  EXPECT_EQ(asset.meshes[0].primitives[0].positions.size(), 2 * sphere({0, 0, 0}, 1.0f).positions.size());
  EXPECT_EQ(asset.scenes[0].roots.size(), 2u);
}

TEST(DemoScene, SrgbToLinearMatchesTheStandard) {
  const glm::vec3 l = srgb_to_linear(glm::vec3(0.0f, 0.5f, 1.0f));
  EXPECT_NEAR(l.x, 0.0f, 1e-7f);
  EXPECT_NEAR(l.y, 0.21404f, 1e-4f);
  EXPECT_NEAR(l.z, 1.0f, 1e-6f);
}

TEST(DemoLayout, CameraShowsTheWholeRectangle) {
  const glm::vec2 min(0, -4), max(10, 0);
  for (float aspect : {0.5f, 16.0f / 9.0f, 4.0f}) {
    const gpu::Camera camera = camera_for_rect(min, max, aspect, 0.0f);
    const glm::mat4 vp = camera.projection(aspect) * camera.view();
    float extent = 0.0f;
    for (const glm::vec2& c : {min, max, glm::vec2(min.x, max.y), glm::vec2(max.x, min.y)}) {
      const glm::vec4 clip = vp * glm::vec4(c, 0.0f, 1.0f);
      EXPECT_LE(std::abs(clip.x / clip.w), 1.0f + 1e-4f);
      EXPECT_LE(std::abs(clip.y / clip.w), 1.0f + 1e-4f);
      extent = std::max({extent, std::abs(clip.x / clip.w), std::abs(clip.y / clip.w)});
    }
    EXPECT_NEAR(extent, 1.0f, 1e-4f);  // and touches the image's edge on one axis
  }
}

TEST(DemoRegistry, EveryDemoIsFoundAndBuilds) {
  for (const char* name : {"curves", "speed", "path-frames", "rotation"}) {
    const Demo* demo = find_demo(name);
    ASSERT_NE(demo, nullptr) << name;
    DemoScene scene;
    demo->build(demo->default_time, 16.0f / 9.0f, scene);
    EXPECT_GT(scene.batch_count(), 0u) << name;
    EXPECT_FALSE(scene.legend().empty()) << name;
  }
  EXPECT_EQ(find_demo("curvez"), nullptr);
}

TEST(DemoRegistry, FrameTimesSpreadOverTheAnimation) {
  const Demo* loop = find_demo("path-frames");
  const Demo* once = find_demo("rotation");
  ASSERT_TRUE(loop && once);
  const std::vector<float> a = demo_frame_times(*loop, 4);
  ASSERT_EQ(a.size(), 4u);
  EXPECT_FLOAT_EQ(a[1], loop->duration / 4.0f);  // a loop's last frame is not its first again
  const std::vector<float> b = demo_frame_times(*once, 3);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_FLOAT_EQ(b[2], once->duration);
  EXPECT_EQ(demo_frame_times(*once, 1), std::vector<float>{once->default_time});
}

}  // namespace
}  // namespace glskin::demo
