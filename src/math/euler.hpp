#pragma once
// Euler angles in all 12 axis orders. Convention: intrinsic rotations composed left to right, so the
// order ABC with angles (a, b, c) means R = R_A(a) · R_B(b) · R_C(c) (right-handed, radians). The
// lecture's R = Rz(φ) · Rx(θ) · Ry(ψ) is EulerOrder::kZXY with angles (φ, θ, ψ).
#include <array>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace glskin::math {

enum class EulerOrder {
  // Tait-Bryan: three different axes.
  kXYZ,
  kXZY,
  kYXZ,
  kYZX,
  kZXY,
  kZYX,
  // Proper Euler: the first axis repeats.
  kXYX,
  kXZX,
  kYXY,
  kYZY,
  kZXZ,
  kZYZ,
};

inline constexpr std::array<EulerOrder, 12> kAllEulerOrders = {
    EulerOrder::kXYZ, EulerOrder::kXZY, EulerOrder::kYXZ, EulerOrder::kYZX,
    EulerOrder::kZXY, EulerOrder::kZYX, EulerOrder::kXYX, EulerOrder::kXZX,
    EulerOrder::kYXY, EulerOrder::kYZY, EulerOrder::kZXZ, EulerOrder::kZYZ};

// The three axes (0 = X, 1 = Y, 2 = Z) in product order, and the order's name ("ZXY").
std::array<int, 3> euler_axes(EulerOrder order);
const char* to_string(EulerOrder order);
bool is_tait_bryan(EulerOrder order);

// Right-handed rotation about one coordinate axis.
glm::mat3 axis_rotation(int axis, float angle);

glm::mat3 euler_to_mat3(const glm::vec3& angles, EulerOrder order);
glm::quat euler_to_quat(const glm::vec3& angles, EulerOrder order);

struct EulerDecomposition {
  glm::vec3 angles{0.0f};
  // The middle angle is at a singularity (±90° for Tait-Bryan, 0° or 180° for proper Euler): the first
  // and third axes coincide and only their sum (or difference) is determined.
  bool gimbal_lock = false;
};

// Angles whose euler_to_mat3 is m (a rotation matrix). Ranges: first and third in (-π, π]; the middle one
// in [-π/2, π/2] (Tait-Bryan) or [0, π] (proper). At gimbal lock (cos or sin of the middle angle below
// lock_tolerance) the third angle is set to 0 and the first takes the whole remaining rotation.
EulerDecomposition euler_from_mat3(const glm::mat3& m, EulerOrder order, float lock_tolerance = 1e-5f);
EulerDecomposition euler_from_quat(const glm::quat& q, EulerOrder order, float lock_tolerance = 1e-5f);

}  // namespace glskin::math
