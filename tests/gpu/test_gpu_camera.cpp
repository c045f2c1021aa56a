// Camera matrices and the automatic framing camera, against the geometry they promise.
#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

#include "gpu/camera.hpp"
#include "gpu/gpu_asset.hpp"

namespace glskin::gpu {
namespace {

TEST(GpuCamera, ViewMapsEyeToOriginAndTargetToMinusZ) {
  Camera camera;
  camera.eye = {1, 2, 5};
  camera.target = {1, 2, 1};
  const glm::mat4 view = camera.view();
  const glm::vec4 eye = view * glm::vec4(camera.eye, 1);
  const glm::vec4 target = view * glm::vec4(camera.target, 1);
  EXPECT_NEAR(glm::length(glm::vec3(eye)), 0.0f, 1e-6f);
  EXPECT_NEAR(target.x, 0.0f, 1e-6f);
  EXPECT_NEAR(target.y, 0.0f, 1e-6f);
  EXPECT_NEAR(target.z, -4.0f, 1e-6f);
}

TEST(GpuCamera, ProjectionPutsNearAndFarAtClipMinusOneAndOne) {
  Camera camera;
  camera.z_near = 0.5f;
  camera.z_far = 20.0f;
  camera.fov_y_degrees = 60.0f;
  const glm::mat4 p = camera.projection(2.0f);
  const glm::vec4 n = p * glm::vec4(0, 0, -0.5f, 1);
  const glm::vec4 f = p * glm::vec4(0, 0, -20.0f, 1);
  EXPECT_NEAR(n.z / n.w, -1.0f, 1e-5f);
  EXPECT_NEAR(f.z / f.w, 1.0f, 1e-5f);
  // A point at the top edge of the vertical fov: y / -z = tan(30 degrees).
  const glm::vec4 top = p * glm::vec4(0, std::tan(glm::radians(30.0f)) * 3.0f, -3.0f, 1);
  EXPECT_NEAR(top.y / top.w, 1.0f, 1e-5f);
  // Horizontally the aspect 2 doubles the extent.
  const glm::vec4 right = p * glm::vec4(2.0f * std::tan(glm::radians(30.0f)) * 3.0f, 0, -3.0f, 1);
  EXPECT_NEAR(right.x / right.w, 1.0f, 1e-5f);
}

// For a box, the framing camera looks at its centre from yaw 25 / pitch 15 degrees, at the distance
// where the bounding sphere touches the tighter of the two fovs, with the sphere between near and far.
void expect_frames(const glm::vec3& min, const glm::vec3& max, float aspect) {
  const Camera camera = frame_bounds(min, max, aspect);
  const glm::vec3 center = 0.5f * (min + max);
  const float radius = 0.5f * glm::length(max - min);
  EXPECT_NEAR(glm::length(camera.target - center), 0.0f, 1e-5f);
  const glm::vec3 offset = camera.eye - center;
  const float distance = glm::length(offset);
  EXPECT_NEAR(glm::degrees(std::atan2(offset.x, offset.z)), 25.0f, 1e-3f);
  EXPECT_NEAR(glm::degrees(std::asin(offset.y / distance)), 15.0f, 1e-3f);
  const float half_v = glm::radians(camera.fov_y_degrees) / 2.0f;
  const float half_h = std::atan(std::tan(half_v) * aspect);
  EXPECT_NEAR(distance, radius / std::sin(std::min(half_v, half_h)), 1e-4f * distance);
  EXPECT_LT(camera.z_near, distance - radius);
  EXPECT_GT(camera.z_near, 0.0f);
  EXPECT_GT(camera.z_far, distance + radius);

  // Every corner of the box lands inside the image (NDC within [-1, 1]) and in front of the camera.
  const glm::mat4 view_projection = camera.projection(aspect) * camera.view();
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner((i & 1) ? max.x : min.x, (i & 2) ? max.y : min.y, (i & 4) ? max.z : min.z);
    const glm::vec4 clip = view_projection * glm::vec4(corner, 1);
    ASSERT_GT(clip.w, 0.0f);
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    EXPECT_LE(std::abs(ndc.x), 1.0f) << i;
    EXPECT_LE(std::abs(ndc.y), 1.0f) << i;
    EXPECT_LE(std::abs(ndc.z), 1.0f) << i;
  }
}

TEST(GpuCamera, FrameBoundsFitsWideTallAndOffsetBoxes) {
  expect_frames({-1, -1, -1}, {1, 1, 1}, 1.0f);
  expect_frames({-3, 0, -0.5f}, {3, 1, 0.5f}, 16.0f / 9.0f);
  expect_frames({10, 20, 30}, {10.5f, 24, 31}, 0.5f);  // tall box, portrait image: horizontal fov binds
}

TEST(GpuCamera, FrameBoundsOfADegenerateBoxIsFinite) {
  for (const Camera& camera :
       {frame_bounds({2, 2, 2}, {2, 2, 2}, 1.0f), frame_bounds({1, 1, 1}, {-1, -1, -1}, 1.0f),
        frame_bounds(glm::vec3(NAN), glm::vec3(NAN), 1.0f)}) {
    EXPECT_TRUE(std::isfinite(glm::length(camera.eye)));
    EXPECT_GT(glm::length(camera.eye - camera.target), 0.0f);
    EXPECT_GT(camera.z_far, camera.z_near);
    EXPECT_GT(camera.z_near, 0.0f);
  }
}

TEST(GpuFlatNormals, IndexedQuadBecomesTwoTrianglesFacingPlusZ) {
  scene::Primitive quad;
  quad.positions = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
  quad.texcoords0 = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  quad.indices = {0, 1, 2, 0, 2, 3};
  const scene::Primitive flat = with_flat_normals(quad);
  ASSERT_EQ(flat.positions.size(), 6u);
  EXPECT_TRUE(flat.indices.empty());
  ASSERT_EQ(flat.normals.size(), 6u);
  ASSERT_EQ(flat.texcoords0.size(), 6u);
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(flat.positions[i], quad.positions[quad.indices[i]]);
    EXPECT_EQ(flat.texcoords0[i], quad.texcoords0[quad.indices[i]]);
    EXPECT_EQ(flat.normals[i], glm::vec3(0, 0, 1));
  }
}

TEST(GpuFlatNormals, StripKeepsOrientationAndFanPivotsOnVertexZero) {
  scene::Primitive strip;
  strip.mode = scene::PrimitiveMode::TriangleStrip;
  // A zig-zag strip in the z = 0 plane: both triangles face +Z once the odd one is reordered.
  strip.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  const scene::Primitive flat = with_flat_normals(strip);
  ASSERT_EQ(flat.positions.size(), 6u);
  EXPECT_EQ(flat.mode, scene::PrimitiveMode::Triangles);
  for (const glm::vec3& n : flat.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
  EXPECT_EQ(flat.positions[3], strip.positions[2]);  // triangle 1 = (v2, v1, v3)
  EXPECT_EQ(flat.positions[4], strip.positions[1]);

  scene::Primitive fan;
  fan.mode = scene::PrimitiveMode::TriangleFan;
  fan.positions = {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}};  // in the x = 0 plane
  const scene::Primitive flat_fan = with_flat_normals(fan);
  ASSERT_EQ(flat_fan.positions.size(), 6u);
  EXPECT_EQ(flat_fan.positions[3], fan.positions[0]);
  // (b - a) x (c - a) = (0,0,1) x (0,1,1) = (-1, 0, 0)
  for (const glm::vec3& n : flat_fan.normals) EXPECT_EQ(n, glm::vec3(-1, 0, 0));
}

TEST(GpuFlatNormals, LinesAndPrimitivesWithNormalsAreUnchanged) {
  scene::Primitive lines;
  lines.mode = scene::PrimitiveMode::Lines;
  lines.positions = {{0, 0, 0}, {1, 0, 0}};
  EXPECT_TRUE(with_flat_normals(lines).normals.empty());
  scene::Primitive triangle;
  triangle.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  triangle.normals = {{1, 0, 0}, {1, 0, 0}, {1, 0, 0}};
  EXPECT_EQ(with_flat_normals(triangle).normals, triangle.normals);
}

// glTF cameras (spec 3.10): the node's world matrix places a camera looking down its local −Z.
glm::mat4 node_world(const glm::vec3& position, float angle, const glm::vec3& axis, const glm::vec3& scale) {
  glm::mat4 m(1.0f);
  m = glm::translate(m, position);
  m = glm::rotate(m, angle, axis);
  return glm::scale(m, scale);
}

TEST(GpuCamera, GltfCameraLooksDownTheNodesMinusZWithItsScaleRemoved) {
  scene::Camera lens;
  lens.yfov = 0.5f;
  lens.znear = 0.25f;
  lens.zfar = 0.0f;
  const glm::vec3 position(1, 2, 3), axis = glm::normalize(glm::vec3(1, 1, 0));
  const float angle = 0.7f;
  const Camera camera = camera_from_gltf(lens, node_world(position, angle, axis, {2, 3, 0.5f}));
  // World points 4 units ahead (−Z of the node) and one unit along its +Y: with the scale removed they
  // sit at view (0, 0, −4) and (0, 1, −4), whatever the node's scale.
  const glm::mat4 rotation = glm::rotate(glm::mat4(1.0f), angle, axis);
  const glm::vec3 ahead = position + glm::vec3(rotation * glm::vec4(0, 0, -4, 0));
  const glm::vec3 above = ahead + glm::vec3(rotation * glm::vec4(0, 1, 0, 0));
  const glm::vec4 a = camera.view() * glm::vec4(ahead, 1), b = camera.view() * glm::vec4(above, 1);
  EXPECT_NEAR(glm::length(glm::vec3(a) - glm::vec3(0, 0, -4)), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::length(glm::vec3(b) - glm::vec3(0, 1, -4)), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::length(camera.eye - position), 0.0f, 1e-6f);
  EXPECT_NEAR(camera.fov_y_degrees, glm::degrees(0.5f), 1e-4f);
}

TEST(GpuCamera, GltfPerspectiveWithoutZfarIsInfinite) {
  scene::Camera lens;
  lens.yfov = 2.0f * std::atan(0.2f);
  lens.znear = 0.1f;
  lens.zfar = 0.0f;
  const Camera camera = camera_from_gltf(lens, glm::mat4(1.0f));
  const glm::mat4 p = camera.projection(1.0f);
  const glm::vec4 near = p * glm::vec4(0, 0, -0.1f, 1), far = p * glm::vec4(0, 0.2f * 1e6f, -1e6f, 1);
  EXPECT_NEAR(near.z / near.w, -1.0f, 1e-5f);
  EXPECT_LT(far.z / far.w, 1.0f);           // a million units away is still in front of the far plane
  EXPECT_NEAR(far.y / far.w, 1.0f, 1e-4f);  // and on the top edge of the field of view
}

TEST(GpuCamera, GltfOrthographicShowsYmagUpAndTheImageAspectAcross) {
  scene::Camera lens;
  lens.perspective = false;
  lens.xmag = 3.0f;
  lens.ymag = 1.5f;
  lens.znear = 1.0f;
  lens.zfar = 11.0f;
  const Camera camera = camera_from_gltf(lens, glm::mat4(1.0f));
  const glm::mat4 p = camera.projection(2.0f);
  const glm::vec4 corner = p * glm::vec4(3.0f, 1.5f, -6.0f, 1);  // x = ymag · aspect, y = ymag
  EXPECT_NEAR(corner.x / corner.w, 1.0f, 1e-6f);
  EXPECT_NEAR(corner.y / corner.w, 1.0f, 1e-6f);
  EXPECT_NEAR(corner.z / corner.w, 0.0f, 1e-6f);  // halfway between near 1 and far 11
  EXPECT_FLOAT_EQ(corner.w, 1.0f);                // no perspective divide
}

TEST(GpuCamera, GltfCameraOnADegenerateNodeStillLooksDownMinusZ) {
  scene::Camera lens;
  glm::mat4 world(0.0f);
  world[3] = glm::vec4(0, 0, 7, 1);
  const Camera camera = camera_from_gltf(lens, world);
  const glm::vec4 origin = camera.view() * glm::vec4(0, 0, 0, 1);
  EXPECT_NEAR(glm::length(glm::vec3(origin) - glm::vec3(0, 0, -7)), 0.0f, 1e-6f);
}

}  // namespace
}  // namespace glskin::gpu
