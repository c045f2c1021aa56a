#pragma once
// Unit dual quaternions for rigid transforms: q̂ = q_r + ε q_d with q_d = ½ (0, t) q_r, where q_r is the
// rotation and t the translation (applied after the rotation). For dual-quaternion skinning
// (Kavan, Collins, Žára, O'Sullivan 2007, "Skinning with dual quaternions").
#include <span>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace glskin::math {

struct DualQuat {
  glm::quat real{1.0f, 0.0f, 0.0f, 0.0f};
  glm::quat dual{0.0f, 0.0f, 0.0f, 0.0f};
};

// x ↦ rotation · x + translation.
DualQuat dual_quat_from_rotation_translation(const glm::quat& rotation, const glm::vec3& translation);
// A rigid matrix (rotation and translation only; scale is not representable).
DualQuat dual_quat_from_mat4(const glm::mat4& rigid);

glm::quat dual_quat_rotation(const DualQuat& dq);     // q_r of a unit dual quaternion
glm::vec3 dual_quat_translation(const DualQuat& dq);  // t = 2 q_d q̄_r (vector part)
glm::mat4 dual_quat_to_mat4(const DualQuat& dq);
glm::vec3 dual_quat_transform_point(const DualQuat& dq, const glm::vec3& p);

// (a_r + ε a_d)(b_r + ε b_d) = a_r b_r + ε (a_r b_d + a_d b_r): the transform "b, then a".
DualQuat dual_quat_multiply(const DualQuat& a, const DualQuat& b);

// Makes ‖q_r‖ = 1 and q_r · q_d = 0 (the two conditions of a unit dual quaternion).
DualQuat dual_quat_normalize(const DualQuat& dq);

// Dual quaternion linear blending (DLB): Σ w_i q̂_i / ‖Σ w_i q̂_i‖. A key on the other hemisphere from the
// first (q_r · first.q_r < 0) enters with its weight negated, since q̂ and -q̂ are the same transform
// and the sum must not cancel (antipodality).
DualQuat dual_quat_blend(std::span<const DualQuat> transforms, std::span<const float> weights);

}  // namespace glskin::math
