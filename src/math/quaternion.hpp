#pragma once
// The lecture's quaternion operations, written out on glm::quat (w, x, y, z) so each formula is visible.
// A quaternion is q = (s, v): scalar part s = q.w, vector part v = (q.x, q.y, q.z).
#include <span>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace glskin::math {

// (s1, v1)(s2, v2) = (s1 s2 - v1·v2, s1 v2 + s2 v1 + v1 × v2).
glm::quat quat_multiply(const glm::quat& a, const glm::quat& b);
glm::quat quat_conjugate(const glm::quat& q);  // (s, -v)
float quat_dot(const glm::quat& a, const glm::quat& b);
float quat_norm(const glm::quat& q);  // sqrt(s² + v·v)
glm::quat quat_normalize(const glm::quat& q);
glm::quat quat_inverse(const glm::quat& q);  // q̄ / ‖q‖²

// exp((s, v)) = e^s (cos‖v‖, sin‖v‖ v/‖v‖); log of a unit quaternion (cos θ, sin θ n) = (0, θ n).
glm::quat quat_exp(const glm::quat& q);
glm::quat quat_log(const glm::quat& q);
// q^t = exp(t log q) for a unit q.
glm::quat quat_pow(const glm::quat& q, float t);

// Rotation by angle (radians, right-handed) about axis: (cos(θ/2), sin(θ/2) n), n = axis / ‖axis‖.
glm::quat quat_from_axis_angle(const glm::vec3& axis, float angle);
struct AxisAngle {
  glm::vec3 axis{1.0f, 0.0f, 0.0f};  // unit; (1,0,0) for the identity
  float angle = 0.0f;                // in [0, 2π)
};
AxisAngle quat_to_axis_angle(const glm::quat& q);

// p' = q · (0, p) · q̄ for a unit q.
glm::vec3 quat_rotate(const glm::quat& q, const glm::vec3& p);

// The rotation matrix of a unit quaternion, and back (Shepperd's method: divide by the largest of
// the four diagonal combinations, so it is stable for every rotation). The result has w >= 0.
glm::mat3 quat_to_mat3(const glm::quat& q);
glm::quat quat_from_mat3(const glm::mat3& m);

// Angle (radians, in [0, π]) of the rotation a⁻¹ b: the distance between two orientations.
float quat_angle_between(const glm::quat& a, const glm::quat& b);

// Linear interpolation, then normalization (nlerp); takes the shorter arc like slerp.
glm::quat nlerp(const glm::quat& a, const glm::quat& b, float t);

// slerp(a, b, t) = (sin((1-t)Ω) a + sin(tΩ) b) / sin Ω, cos Ω = a·b. b is negated first when a·b < 0
// (q and -q are the same rotation; the other sign is the long way round). Nearly parallel keys
// (sin Ω → 0) fall back to nlerp.
glm::quat slerp(const glm::quat& a, const glm::quat& b, float t);
// The same without the sign choice: interpolates between exactly these two quaternions.
glm::quat slerp_direct(const glm::quat& a, const glm::quat& b, float t);

// Shoemake's intermediate control point at key q_i: s_i = q_i exp(-(log(q_i⁻¹ q_{i+1}) + log(q_i⁻¹ q_{i-1}))
// / 4).
glm::quat squad_control_point(const glm::quat& previous, const glm::quat& current, const glm::quat& next);
// squad(q_i, q_{i+1}, s_i, s_{i+1}, t) = slerp(slerp(q_i, q_{i+1}, t), slerp(s_i, s_{i+1}, t), 2t(1-t)).
glm::quat squad(const glm::quat& q0, const glm::quat& q1, const glm::quat& s0, const glm::quat& s1, float t);

// Squad through a sequence of orientation keys at unit parameter spacing (key i at u = i): passes
// through every key and is C1 there. The keys' signs are aligned first (each key on the side of its
// predecessor), and the end keys are their own control points.
class SquadSpline {
 public:
  explicit SquadSpline(std::vector<glm::quat> keys);
  glm::quat evaluate(float u) const;  // u in [0, key_count - 1], clamped; identity without keys
  std::size_t key_count() const { return keys_.size(); }
  const std::vector<glm::quat>& keys() const { return keys_; }          // sign-aligned
  const std::vector<glm::quat>& controls() const { return controls_; }  // s_i

 private:
  std::vector<glm::quat> keys_;
  std::vector<glm::quat> controls_;
};

// Spherical Bézier curve of any degree: de Casteljau with slerp in place of linear interpolation.
glm::quat spherical_bezier(std::span<const glm::quat> controls, float t);

}  // namespace glskin::math
