// Dual quaternions: construction, conversion, composition, normalization, blending.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/constants.hpp>

#include "math/dual_quat.hpp"
#include "math/quaternion.hpp"

namespace glskin::math {
namespace {

constexpr float kPi = glm::pi<float>();

void expect_near(const glm::vec3& a, const glm::vec3& b, float tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(DualQuat, TransformsAPointAsRotationThenTranslation) {
  const glm::quat r = quat_from_axis_angle({0, 0, 1}, kPi / 2);
  const DualQuat dq = dual_quat_from_rotation_translation(r, {1, 2, 3});
  // Rz(90°) (1, 0, 0) = (0, 1, 0), plus t.
  expect_near(dual_quat_transform_point(dq, {1, 0, 0}), {1, 3, 3}, 1e-6f);
  expect_near(dual_quat_translation(dq), {1, 2, 3}, 1e-6f);
  EXPECT_NEAR(quat_dot(dq.real, dq.dual), 0.0f, 1e-6f);  // unit: q_r ⟂ q_d
}

TEST(DualQuat, MatrixRoundTrip) {
  const glm::quat r = quat_from_axis_angle({1, -1, 2}, 2.3f);
  const DualQuat dq = dual_quat_from_rotation_translation(r, {-0.5f, 4, 1});
  const glm::mat4 m = dual_quat_to_mat4(dq);
  const glm::vec3 p(0.3f, -2, 5);
  expect_near(glm::vec3(m * glm::vec4(p, 1)), dual_quat_transform_point(dq, p), 1e-5f);
  expect_near(glm::vec3(m[3]), {-0.5f, 4, 1}, 1e-5f);
  const DualQuat back = dual_quat_from_mat4(m);
  expect_near(dual_quat_transform_point(back, p), dual_quat_transform_point(dq, p), 1e-5f);
}

TEST(DualQuat, ProductComposesTransforms) {
  const DualQuat a = dual_quat_from_rotation_translation(quat_from_axis_angle({0, 1, 0}, 0.7f), {1, 0, 0});
  const DualQuat b = dual_quat_from_rotation_translation(quat_from_axis_angle({1, 0, 0}, -1.1f), {0, 2, -1});
  const glm::vec3 p(1, 2, 3);
  expect_near(dual_quat_transform_point(dual_quat_multiply(a, b), p),
              dual_quat_transform_point(a, dual_quat_transform_point(b, p)), 1e-5f);
  const glm::mat4 m = dual_quat_to_mat4(a) * dual_quat_to_mat4(b);
  expect_near(dual_quat_transform_point(dual_quat_multiply(a, b), p), glm::vec3(m * glm::vec4(p, 1)), 1e-5f);
}

TEST(DualQuat, NormalizeRestoresUnitConditions) {
  DualQuat dq = dual_quat_from_rotation_translation(quat_from_axis_angle({0, 0, 1}, 1.0f), {3, 0, 0});
  dq.real = glm::quat(2 * dq.real.w, 2 * dq.real.x, 2 * dq.real.y, 2 * dq.real.z);
  dq.dual = glm::quat(2 * dq.dual.w, 2 * dq.dual.x, 2 * dq.dual.y, 2 * dq.dual.z);
  const DualQuat n = dual_quat_normalize(dq);
  EXPECT_NEAR(quat_norm(n.real), 1.0f, 1e-6f);
  EXPECT_NEAR(quat_dot(n.real, n.dual), 0.0f, 1e-6f);
  expect_near(dual_quat_translation(n), {3, 0, 0}, 1e-5f);
}

TEST(DualQuat, BlendOfTwoIsTheScrewMidpoint) {
  // Rotations by 0° and 90° about the Z axis through c = (1, 0, 0): the equal-weight blend is the
  // rotation by 45° about the same axis (a screw motion; LBS would shrink towards the axis).
  const glm::vec3 c(1, 0, 0);
  auto about_c = [&](float angle) {
    const glm::quat r = quat_from_axis_angle({0, 0, 1}, angle);
    return dual_quat_from_rotation_translation(r, c - quat_rotate(r, c));
  };
  const std::vector<DualQuat> dq = {about_c(0.0f), about_c(kPi / 2)};
  const std::vector<float> w = {0.5f, 0.5f};
  const DualQuat mid = dual_quat_blend(dq, w);
  const glm::vec3 p(3, 0, 1);
  const glm::vec3 expected = c + quat_rotate(quat_from_axis_angle({0, 0, 1}, kPi / 4), p - c);
  expect_near(dual_quat_transform_point(mid, p), expected, 1e-5f);
}

TEST(DualQuat, BlendFixesAntipodality) {
  const DualQuat a = dual_quat_from_rotation_translation(quat_from_axis_angle({0, 1, 0}, 0.4f), {1, 1, 0});
  DualQuat minus_a = a;  // the same transform with the opposite sign
  minus_a.real = glm::quat(-a.real.w, -a.real.x, -a.real.y, -a.real.z);
  minus_a.dual = glm::quat(-a.dual.w, -a.dual.x, -a.dual.y, -a.dual.z);
  const std::vector<DualQuat> dq = {a, minus_a};
  const std::vector<float> w = {0.5f, 0.5f};
  const glm::vec3 p(0, 2, 5);
  // Without the fix the sum would be zero; with it the blend is the transform itself.
  expect_near(dual_quat_transform_point(dual_quat_blend(dq, w), p), dual_quat_transform_point(a, p), 1e-5f);
}

}  // namespace
}  // namespace glskin::math
