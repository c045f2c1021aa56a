// Euler angles in all 12 orders: to and from matrices and quaternions, and gimbal lock.
#include <cmath>

#include <gtest/gtest.h>
#include <glm/gtc/constants.hpp>

#include "math/euler.hpp"
#include "math/quaternion.hpp"

namespace glskin::math {
namespace {

constexpr float kPi = glm::pi<float>();

void expect_near(const glm::mat3& a, const glm::mat3& b, float tolerance) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(a[c][r], b[c][r], tolerance) << "column " << c << " row " << r;
}

// Angle sets inside the canonical ranges, away from the singularities.
std::vector<glm::vec3> samples(EulerOrder order) {
  if (is_tait_bryan(order))
    return {{0.3f, -0.4f, 1.1f}, {-2.5f, 1.2f, 2.9f}, {1.7f, 0.05f, -0.6f}, {3.0f, -1.4f, -3.0f}};
  return {{0.3f, 0.4f, 1.1f}, {-2.5f, 2.9f, 2.0f}, {1.7f, 0.05f, -0.6f}, {-3.0f, 1.5f, 3.0f}};
}

TEST(Euler, AxisRotationsAreRightHanded) {
  const glm::mat3 rz = axis_rotation(2, kPi / 2);
  EXPECT_NEAR((rz * glm::vec3(1, 0, 0)).y, 1.0f, 1e-6f);
  const glm::mat3 rx = axis_rotation(0, kPi / 2);
  EXPECT_NEAR((rx * glm::vec3(0, 1, 0)).z, 1.0f, 1e-6f);
  const glm::mat3 ry = axis_rotation(1, kPi / 2);
  EXPECT_NEAR((ry * glm::vec3(0, 0, 1)).x, 1.0f, 1e-6f);
}

TEST(Euler, LectureOrderIsRzRxRy) {
  const glm::vec3 a(0.4f, -0.7f, 1.2f);  // (φ, θ, ψ)
  expect_near(euler_to_mat3(a, EulerOrder::kZXY),
              axis_rotation(2, a[0]) * axis_rotation(0, a[1]) * axis_rotation(1, a[2]), 1e-6f);
  EXPECT_STREQ(to_string(EulerOrder::kZXY), "ZXY");
}

TEST(Euler, MatrixRoundTripAllOrders) {
  for (EulerOrder order : kAllEulerOrders) {
    for (const glm::vec3& a : samples(order)) {
      const EulerDecomposition d = euler_from_mat3(euler_to_mat3(a, order), order);
      EXPECT_FALSE(d.gimbal_lock) << to_string(order);
      EXPECT_NEAR(d.angles[0], a[0], 1e-4f) << to_string(order);
      EXPECT_NEAR(d.angles[1], a[1], 1e-4f) << to_string(order);
      EXPECT_NEAR(d.angles[2], a[2], 1e-4f) << to_string(order);
    }
  }
}

TEST(Euler, QuaternionAgreesWithMatrixAllOrders) {
  for (EulerOrder order : kAllEulerOrders) {
    for (const glm::vec3& a : samples(order)) {
      const glm::quat q = euler_to_quat(a, order);
      expect_near(quat_to_mat3(q), euler_to_mat3(a, order), 1e-5f);
      const EulerDecomposition d = euler_from_quat(q, order);
      EXPECT_NEAR(d.angles[0], a[0], 1e-4f) << to_string(order);
      EXPECT_NEAR(d.angles[1], a[1], 1e-4f) << to_string(order);
      EXPECT_NEAR(d.angles[2], a[2], 1e-4f) << to_string(order);
      // matrix → quaternion → matrix closes the triangle.
      expect_near(quat_to_mat3(quat_from_mat3(euler_to_mat3(a, order))), euler_to_mat3(a, order), 1e-5f);
    }
  }
}

TEST(Euler, ArbitraryRotationDecomposesInEveryOrder) {
  const glm::mat3 m = quat_to_mat3(quat_from_axis_angle({0.3f, -1.0f, 0.6f}, 2.2f));
  for (EulerOrder order : kAllEulerOrders) {
    const EulerDecomposition d = euler_from_mat3(m, order);
    expect_near(euler_to_mat3(d.angles, order), m, 1e-5f);
  }
}

TEST(Euler, GimbalLockTaitBryan) {
  // Middle angle +90° or -90°: first and third axes coincide. Documented choice: third angle 0, the first
  // takes the rest; the matrix is reproduced exactly.
  for (EulerOrder order : kAllEulerOrders) {
    if (!is_tait_bryan(order)) continue;
    for (float middle : {kPi / 2, -kPi / 2}) {
      const glm::vec3 a(0.3f, middle, 0.5f);
      const glm::mat3 m = euler_to_mat3(a, order);
      const EulerDecomposition d = euler_from_mat3(m, order);
      EXPECT_TRUE(d.gimbal_lock) << to_string(order);
      EXPECT_EQ(d.angles[2], 0.0f);
      EXPECT_NEAR(d.angles[1], middle, 1e-3f);
      expect_near(euler_to_mat3(d.angles, order), m, 1e-5f);
      // R_j(β) R_k(c) = R_i(ε sin β · c) R_j(β) (ε = +1 for the cyclic orders XYZ, YZX, ZXY), so the first
      // angle becomes a + ε sin β · c: 0.8 or -0.2.
      const bool cyclic = order == EulerOrder::kXYZ || order == EulerOrder::kYZX || order == EulerOrder::kZXY;
      const float expected = 0.3f + (cyclic ? 1.0f : -1.0f) * (middle > 0.0f ? 1.0f : -1.0f) * 0.5f;
      EXPECT_NEAR(d.angles[0], expected, 1e-4f) << to_string(order);
    }
  }
}

TEST(Euler, GimbalLockProperEuler) {
  for (EulerOrder order : kAllEulerOrders) {
    if (is_tait_bryan(order)) continue;
    for (float middle : {0.0f, kPi}) {
      const glm::vec3 a(0.3f, middle, 0.5f);
      const glm::mat3 m = euler_to_mat3(a, order);
      const EulerDecomposition d = euler_from_mat3(m, order);
      EXPECT_TRUE(d.gimbal_lock) << to_string(order);
      EXPECT_EQ(d.angles[2], 0.0f);
      EXPECT_NEAR(d.angles[1], middle, 1e-3f);
      expect_near(euler_to_mat3(d.angles, order), m, 1e-5f);
      // b = 0: a + c = 0.8; b = π: a - c = -0.2.
      EXPECT_NEAR(d.angles[0], middle == 0.0f ? 0.8f : -0.2f, 1e-4f) << to_string(order);
    }
  }
}

TEST(Euler, AllTwelveOrdersAreDistinct) {
  const glm::vec3 a(0.3f, 0.4f, 0.5f);
  for (std::size_t i = 0; i < kAllEulerOrders.size(); ++i)
    for (std::size_t j = i + 1; j < kAllEulerOrders.size(); ++j) {
      const glm::mat3 d = euler_to_mat3(a, kAllEulerOrders[i]) - euler_to_mat3(a, kAllEulerOrders[j]);
      float diff = 0.0f;
      for (int c = 0; c < 3; ++c) diff += glm::length(d[c]);
      EXPECT_GT(diff, 1e-2f);
    }
}

}  // namespace
}  // namespace glskin::math
