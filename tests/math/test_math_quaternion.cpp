// Quaternion operations and interpolation (slerp, nlerp, squad, spherical Bézier).
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include "math/quaternion.hpp"

namespace glskin::math {
namespace {

constexpr float kPi = glm::pi<float>();

void expect_near(const glm::vec3& a, const glm::vec3& b, float tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}
void expect_near(const glm::quat& a, const glm::quat& b, float tolerance) {
  EXPECT_NEAR(a.w, b.w, tolerance);
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}
// Same rotation: q or -q.
void expect_same_rotation(const glm::quat& a, const glm::quat& b, float tolerance) {
  EXPECT_NEAR(std::abs(quat_dot(quat_normalize(a), quat_normalize(b))), 1.0f, tolerance);
}

TEST(Quaternion, HamiltonProductByHand) {
  const glm::quat i(0, 1, 0, 0), j(0, 0, 1, 0), k(0, 0, 0, 1);
  expect_near(quat_multiply(i, j), k, 0.0f);                       // ij = k
  expect_near(quat_multiply(j, i), glm::quat(0, 0, 0, -1), 0.0f);  // ji = -k
  expect_near(quat_multiply(i, i), glm::quat(-1, 0, 0, 0), 0.0f);
  // (1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k) = -60 + 12i + 30j + 24k.
  expect_near(quat_multiply(glm::quat(1, 2, 3, 4), glm::quat(5, 6, 7, 8)), glm::quat(-60, 12, 30, 24), 0.0f);
  // Agrees with GLM's operator*.
  const glm::quat a(0.3f, -0.2f, 0.9f, 0.1f), b(-0.5f, 0.4f, 0.2f, 0.7f);
  expect_near(quat_multiply(a, b), a * b, 1e-6f);
}

TEST(Quaternion, ConjugateNormInverse) {
  const glm::quat q(1, 2, 3, 4);
  expect_near(quat_conjugate(q), glm::quat(1, -2, -3, -4), 0.0f);
  EXPECT_FLOAT_EQ(quat_norm(q), std::sqrt(30.0f));
  expect_near(quat_multiply(q, quat_inverse(q)), glm::quat(1, 0, 0, 0), 1e-6f);
  expect_near(quat_multiply(quat_inverse(q), q), glm::quat(1, 0, 0, 0), 1e-6f);
  EXPECT_NEAR(quat_norm(quat_normalize(q)), 1.0f, 1e-6f);
}

TEST(Quaternion, ExpLogRoundTripAndPow) {
  const glm::quat q = quat_from_axis_angle({1, 2, -1}, 1.3f);
  const glm::quat l = quat_log(q);
  EXPECT_NEAR(l.w, 0.0f, 1e-6f);
  // log of (cos θ/2, sin θ/2 n) is (0, θ/2 n).
  EXPECT_NEAR(glm::length(glm::vec3(l.x, l.y, l.z)), 0.65f, 1e-6f);
  expect_near(quat_exp(l), q, 1e-6f);
  // exp(0) = 1, and q^2 rotates twice as far.
  expect_near(quat_exp(glm::quat(0, 0, 0, 0)), glm::quat(1, 0, 0, 0), 0.0f);
  expect_near(quat_pow(q, 2.0f), quat_multiply(q, q), 1e-5f);
  expect_near(quat_pow(q, 0.5f), quat_from_axis_angle({1, 2, -1}, 0.65f), 1e-6f);
}

TEST(Quaternion, AxisAngleAndRotationOfAPoint) {
  const glm::quat q = quat_from_axis_angle({0, 0, 2}, kPi / 2);
  EXPECT_NEAR(q.w, std::sqrt(0.5f), 1e-7f);
  EXPECT_NEAR(quat_norm(q), 1.0f, 1e-7f);
  // +90° about Z takes X to Y, Y to -X (right-handed).
  expect_near(quat_rotate(q, {1, 0, 0}), {0, 1, 0}, 1e-6f);
  expect_near(quat_rotate(q, {0, 1, 0}), {-1, 0, 0}, 1e-6f);
  expect_near(quat_rotate(q, {0, 0, 3}), {0, 0, 3}, 1e-6f);
  const AxisAngle aa = quat_to_axis_angle(quat_from_axis_angle({1, 1, 0}, 2.0f));
  expect_near(aa.axis, glm::normalize(glm::vec3(1, 1, 0)), 1e-6f);
  EXPECT_NEAR(aa.angle, 2.0f, 1e-6f);
  EXPECT_EQ(quat_to_axis_angle(glm::quat(1, 0, 0, 0)).angle, 0.0f);
  // 120° about (1,1,1) cycles the axes.
  expect_near(quat_rotate(quat_from_axis_angle({1, 1, 1}, 2 * kPi / 3), {1, 0, 0}), {0, 1, 0}, 1e-6f);
}

TEST(Quaternion, MatrixRoundTripIncludingLargeAngles) {
  for (const auto& [axis, angle] :
       {std::pair{glm::vec3(1, 0, 0), 0.4f}, std::pair{glm::vec3(0, 1, 1), 3.1f},
        std::pair{glm::vec3(1, -2, 0.5f), 2.5f}, std::pair{glm::vec3(0, 0, 1), kPi},
        std::pair{glm::vec3(1, 0, 0), kPi}, std::pair{glm::vec3(0, 1, 0), kPi}}) {
    const glm::quat q = quat_from_axis_angle(axis, angle);
    const glm::mat3 m = quat_to_mat3(q);
    // Columns are the rotated axes.
    expect_near(m[0], quat_rotate(q, {1, 0, 0}), 1e-6f);
    expect_near(m[1], quat_rotate(q, {0, 1, 0}), 1e-6f);
    expect_near(m[2], quat_rotate(q, {0, 0, 1}), 1e-6f);
    expect_same_rotation(quat_from_mat3(m), q, 1e-6f);
    EXPECT_GE(quat_from_mat3(m).w, 0.0f);
  }
}

TEST(Slerp, EndpointsAndUnitNorm) {
  const glm::quat a = quat_from_axis_angle({0, 1, 0}, 0.2f), b = quat_from_axis_angle({1, 0, 1}, 2.0f);
  expect_near(slerp(a, b, 0.0f), a, 1e-6f);
  expect_near(slerp(a, b, 1.0f), b, 1e-6f);
  for (float t = 0.0f; t <= 1.0f; t += 0.1f) {
    EXPECT_NEAR(quat_norm(slerp(a, b, t)), 1.0f, 1e-6f);
    EXPECT_NEAR(quat_norm(nlerp(a, b, t)), 1.0f, 1e-6f);
  }
}

TEST(Slerp, ConstantAngularVelocity) {
  const glm::quat a = quat_from_axis_angle({0, 1, 0}, 0.3f), b = quat_from_axis_angle({1, 1, 0}, 2.4f);
  const float total = quat_angle_between(a, b);
  for (float t = 0.0f; t <= 1.0f; t += 0.125f)
    EXPECT_NEAR(quat_angle_between(a, slerp(a, b, t)), t * total, 1e-4f);
  // nlerp does not: at t = 1/4 it has gone further than a quarter of the angle... (it is fastest mid-way).
  EXPECT_GT(std::abs(quat_angle_between(a, nlerp(a, b, 0.25f)) - 0.25f * total), 1e-2f);
}

TEST(Slerp, TakesTheShortestPathWithOppositeSignKeys) {
  const glm::quat a = quat_from_axis_angle({0, 0, 1}, 0.0f);
  const glm::quat b = quat_from_axis_angle({0, 0, 1}, 0.5f);
  const glm::quat minus_b(-b.w, -b.x, -b.y, -b.z);
  ASSERT_LT(quat_dot(a, minus_b), 0.0f);
  // Halfway between 0 and 0.5 rad is 0.25 rad, not the long way (0.25 - π).
  const glm::quat mid = slerp(a, minus_b, 0.5f);
  expect_near(quat_rotate(mid, {1, 0, 0}), {std::cos(0.25f), std::sin(0.25f), 0}, 1e-5f);
  expect_same_rotation(mid, quat_from_axis_angle({0, 0, 1}, 0.25f), 1e-6f);
  // slerp_direct goes the long way: the rotation at t = 1/2 is 0.25 - π (i.e. 0.25 + π).
  expect_same_rotation(slerp_direct(a, minus_b, 0.5f), quat_from_axis_angle({0, 0, 1}, 0.25f + kPi), 1e-5f);
}

TEST(Slerp, NearlyParallelFallback) {
  const glm::quat a = quat_from_axis_angle({0, 1, 0}, 1.0f),
                  b = quat_from_axis_angle({0, 1, 0}, 1.0f + 1e-5f);
  const glm::quat m = slerp(a, b, 0.5f);
  EXPECT_FALSE(std::isnan(m.w));
  EXPECT_NEAR(quat_norm(m), 1.0f, 1e-6f);
  expect_same_rotation(m, a, 1e-6f);
  const glm::quat same = slerp(a, a, 0.3f);
  expect_near(same, a, 1e-6f);
}

std::vector<glm::quat> orientation_keys() {
  return {quat_from_axis_angle({0, 1, 0}, 0.0f), quat_from_axis_angle({0, 1, 0}, 1.0f),
          quat_from_axis_angle({1, 0, 0}, 0.8f), quat_from_axis_angle({1, 1, 1}, -1.5f),
          quat_from_axis_angle({0, 0, 1}, 2.0f)};
}

TEST(Squad, PassesThroughTheKeys) {
  const auto keys = orientation_keys();
  const SquadSpline s(keys);
  for (std::size_t i = 0; i < keys.size(); ++i)
    expect_same_rotation(s.evaluate(static_cast<float>(i)), keys[i], 1e-6f);
  for (float u = 0.0f; u <= 4.0f; u += 0.1f) EXPECT_NEAR(quat_norm(s.evaluate(u)), 1.0f, 1e-5f);
}

TEST(Squad, IsC1AtTheKeys) {
  auto keys = orientation_keys();
  keys[3] = glm::quat(-keys[3].w, -keys[3].x, -keys[3].y, -keys[3].z);  // a sign flip must not matter
  const SquadSpline s(keys);
  const float h = 1e-3f;
  for (float u : {1.0f, 2.0f, 3.0f}) {
    const glm::quat q = s.evaluate(u), before = s.evaluate(u - h), after = s.evaluate(u + h);
    const glm::quat left = (q - before) / h, right = (after - q) / h;
    // One-sided differences agree to O(h) for a C1 curve; a corner would differ by O(1).
    expect_near(left, right, 1e-2f);
    EXPECT_GT(glm::length(glm::vec4(left.x, left.y, left.z, left.w)), 0.1f);  // and it is really moving
  }
}

TEST(Squad, PiecewiseSlerpIsNotC1ButSquadIs) {
  // Control for the test above: plain slerp between the same keys has a corner at key 1.
  const auto keys = orientation_keys();
  const float h = 1e-3f;
  const glm::quat left = (keys[1] - slerp(keys[0], keys[1], 1.0f - h)) / h;
  const glm::quat right = (slerp(keys[1], keys[2], h) - keys[1]) / h;
  EXPECT_GT(glm::length(glm::vec4(left.x - right.x, left.y - right.y, left.z - right.z, left.w - right.w)),
            0.1f);
}

TEST(Squad, ControlPointOfCollinearKeysIsTheKey) {
  // Keys at equal steps about one axis: log(q⁻¹ q_next) = -log(q⁻¹ q_prev), so s_i = q_i.
  const glm::vec3 axis(0, 1, 0);
  const glm::quat s = squad_control_point(quat_from_axis_angle(axis, 0.2f), quat_from_axis_angle(axis, 0.7f),
                                          quat_from_axis_angle(axis, 1.2f));
  expect_near(s, quat_from_axis_angle(axis, 0.7f), 1e-6f);
}

TEST(SphericalBezier, EndpointsAndLinearCase) {
  const std::vector<glm::quat> c = {
      quat_from_axis_angle({0, 1, 0}, 0.0f), quat_from_axis_angle({1, 0, 0}, 1.0f),
      quat_from_axis_angle({0, 0, 1}, 1.0f), quat_from_axis_angle({0, 1, 0}, 2.0f)};
  expect_same_rotation(spherical_bezier(c, 0.0f), c[0], 1e-6f);
  expect_same_rotation(spherical_bezier(c, 1.0f), c[3], 1e-6f);
  EXPECT_NEAR(quat_norm(spherical_bezier(c, 0.4f)), 1.0f, 1e-5f);
  // Degree 1 is slerp; control points on one great circle at equal steps give constant speed.
  const std::vector<glm::quat> line = {quat_from_axis_angle({0, 1, 0}, 0.0f),
                                       quat_from_axis_angle({0, 1, 0}, 1.0f),
                                       quat_from_axis_angle({0, 1, 0}, 2.0f)};
  expect_same_rotation(spherical_bezier(line, 0.25f), quat_from_axis_angle({0, 1, 0}, 0.5f), 1e-6f);
  expect_near(spherical_bezier(std::vector<glm::quat>{c[0], c[1]}, 0.3f), slerp(c[0], c[1], 0.3f), 1e-6f);
}

}  // namespace
}  // namespace glskin::math
