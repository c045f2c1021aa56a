#include "math/dual_quat.hpp"

#include <glm/mat3x3.hpp>

#include "math/quaternion.hpp"

namespace glskin::math {
namespace {

glm::quat scaled(const glm::quat& q, float s) {
  return glm::quat(s * q.w, s * q.x, s * q.y, s * q.z);
}
glm::quat added(const glm::quat& a, const glm::quat& b) {
  return glm::quat(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z);
}

}  // namespace

DualQuat dual_quat_from_rotation_translation(const glm::quat& rotation, const glm::vec3& translation) {
  const glm::quat r = quat_normalize(rotation);
  const glm::quat t(0.0f, translation.x, translation.y, translation.z);
  return DualQuat{r, scaled(quat_multiply(t, r), 0.5f)};
}

DualQuat dual_quat_from_mat4(const glm::mat4& rigid) {
  return dual_quat_from_rotation_translation(quat_from_mat3(glm::mat3(rigid)), glm::vec3(rigid[3]));
}

glm::quat dual_quat_rotation(const DualQuat& dq) {
  return dq.real;
}

glm::vec3 dual_quat_translation(const DualQuat& dq) {
  const glm::quat t = scaled(quat_multiply(dq.dual, quat_conjugate(dq.real)), 2.0f);
  return glm::vec3(t.x, t.y, t.z);
}

glm::mat4 dual_quat_to_mat4(const DualQuat& dq) {
  glm::mat4 m(quat_to_mat3(dq.real));
  m[3] = glm::vec4(dual_quat_translation(dq), 1.0f);
  return m;
}

glm::vec3 dual_quat_transform_point(const DualQuat& dq, const glm::vec3& p) {
  return quat_rotate(dq.real, p) + dual_quat_translation(dq);
}

DualQuat dual_quat_multiply(const DualQuat& a, const DualQuat& b) {
  return DualQuat{quat_multiply(a.real, b.real),
                  added(quat_multiply(a.real, b.dual), quat_multiply(a.dual, b.real))};
}

DualQuat dual_quat_normalize(const DualQuat& dq) {
  const float n = quat_norm(dq.real);
  const glm::quat r = scaled(dq.real, 1.0f / n);
  glm::quat d = scaled(dq.dual, 1.0f / n);
  // Remove the part of q_d along q_r: ‖q̂‖ = ‖q_r‖ + ε (q_r · q_d) / ‖q_r‖ must be 1 + ε 0.
  d = added(d, scaled(r, -quat_dot(r, d)));
  return DualQuat{r, d};
}

DualQuat dual_quat_blend(std::span<const DualQuat> transforms, std::span<const float> weights) {
  DualQuat sum{glm::quat(0.0f, 0.0f, 0.0f, 0.0f), glm::quat(0.0f, 0.0f, 0.0f, 0.0f)};
  if (transforms.empty()) return DualQuat{};
  const glm::quat pivot = transforms[0].real;
  for (std::size_t i = 0; i < transforms.size(); ++i) {
    const float w = quat_dot(transforms[i].real, pivot) < 0.0f ? -weights[i] : weights[i];
    sum.real = added(sum.real, scaled(transforms[i].real, w));
    sum.dual = added(sum.dual, scaled(transforms[i].dual, w));
  }
  return dual_quat_normalize(sum);
}

}  // namespace glskin::math
