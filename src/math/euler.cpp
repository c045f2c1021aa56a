#include "math/euler.hpp"

#include <algorithm>
#include <cmath>

#include "math/quaternion.hpp"

namespace glskin::math {
namespace {

// +1 when (i, j, k) is a cyclic (even) permutation of (0, 1, 2): e_i × e_j = +e_k; else -1.
float parity(int i, int j, int k) {
  return ((j - i + 3) % 3 == 1 && (k - j + 3) % 3 == 1) ? 1.0f : -1.0f;
}

}  // namespace

std::array<int, 3> euler_axes(EulerOrder order) {
  switch (order) {
    case EulerOrder::kXYZ:
      return {0, 1, 2};
    case EulerOrder::kXZY:
      return {0, 2, 1};
    case EulerOrder::kYXZ:
      return {1, 0, 2};
    case EulerOrder::kYZX:
      return {1, 2, 0};
    case EulerOrder::kZXY:
      return {2, 0, 1};
    case EulerOrder::kZYX:
      return {2, 1, 0};
    case EulerOrder::kXYX:
      return {0, 1, 0};
    case EulerOrder::kXZX:
      return {0, 2, 0};
    case EulerOrder::kYXY:
      return {1, 0, 1};
    case EulerOrder::kYZY:
      return {1, 2, 1};
    case EulerOrder::kZXZ:
      return {2, 0, 2};
    case EulerOrder::kZYZ:
      return {2, 1, 2};
  }
  return {0, 1, 2};
}

const char* to_string(EulerOrder order) {
  static constexpr const char* kNames[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",
                                           "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"};
  return kNames[static_cast<int>(order)];
}

bool is_tait_bryan(EulerOrder order) {
  const auto a = euler_axes(order);
  return a[0] != a[2];
}

glm::mat3 axis_rotation(int axis, float angle) {
  const float c = std::cos(angle), s = std::sin(angle);
  const int j = (axis + 1) % 3, k = (axis + 2) % 3;
  glm::mat3 m(1.0f);
  // In the plane (e_j, e_k): e_j → c e_j + s e_k, e_k → -s e_j + c e_k (m[column][row]).
  m[j][j] = c;
  m[j][k] = s;
  m[k][j] = -s;
  m[k][k] = c;
  return m;
}

glm::mat3 euler_to_mat3(const glm::vec3& angles, EulerOrder order) {
  const auto a = euler_axes(order);
  return axis_rotation(a[0], angles[0]) * axis_rotation(a[1], angles[1]) * axis_rotation(a[2], angles[2]);
}

glm::quat euler_to_quat(const glm::vec3& angles, EulerOrder order) {
  const auto a = euler_axes(order);
  auto q = [](int axis, float angle) {
    glm::vec3 e(0.0f);
    e[axis] = 1.0f;
    return quat_from_axis_angle(e, angle);
  };
  return quat_multiply(quat_multiply(q(a[0], angles[0]), q(a[1], angles[1])), q(a[2], angles[2]));
}

EulerDecomposition euler_from_mat3(const glm::mat3& m, EulerOrder order, float lock_tolerance) {
  auto r = [&m](int row, int col) { return m[col][row]; };
  const auto axes = euler_axes(order);
  const int i = axes[0], j = axes[1];
  EulerDecomposition d;
  if (is_tait_bryan(order)) {
    // R = R_i(a) R_j(b) R_k(c), ε the parity of (i, j, k). Expanding the product:
    // r(i,k) = ε sin b, r(i,j) = -ε cos b sin c, r(i,i) = cos b cos c,
    // r(j,k) = -ε sin a cos b, r(k,k) = cos a cos b.
    const int k = axes[2];
    const float e = parity(i, j, k);
    const float cos_b = std::hypot(r(i, i), r(i, j));
    d.angles[1] = std::atan2(e * r(i, k), cos_b);
    if (cos_b > lock_tolerance) {
      d.angles[0] = std::atan2(-e * r(j, k), r(k, k));
      d.angles[2] = std::atan2(-e * r(i, j), r(i, i));
    } else {
      // Lock: c = 0, so R = R_i(a) R_j(b) and column j is R_i(a) e_j = cos a e_j + ε sin a e_k.
      d.gimbal_lock = true;
      d.angles[0] = std::atan2(e * r(k, j), r(j, j));
      d.angles[2] = 0.0f;
    }
  } else {
    // R = R_i(a) R_j(b) R_i(c), m the remaining axis, ε the parity of (i, j, m):
    // r(i,i) = cos b, r(i,j) = sin b sin c, r(i,m) = ε sin b cos c, r(j,i) = sin b sin a, r(m,i) = -ε sin b
    // cos a.
    const int m_axis = 3 - i - j;
    const float e = parity(i, j, m_axis);
    const float sin_b = std::hypot(r(i, j), r(i, m_axis));
    d.angles[1] = std::atan2(sin_b, r(i, i));
    if (sin_b > lock_tolerance) {
      d.angles[0] = std::atan2(r(j, i), -e * r(m_axis, i));
      d.angles[2] = std::atan2(r(i, j), e * r(i, m_axis));
    } else {
      // Lock (b = 0 or π): c = 0, so column j is R_i(a) e_j = cos a e_j + ε sin a e_m.
      d.gimbal_lock = true;
      d.angles[0] = std::atan2(e * r(m_axis, j), r(j, j));
      d.angles[2] = 0.0f;
    }
  }
  return d;
}

EulerDecomposition euler_from_quat(const glm::quat& q, EulerOrder order, float lock_tolerance) {
  return euler_from_mat3(quat_to_mat3(quat_normalize(q)), order, lock_tolerance);
}

}  // namespace glskin::math
