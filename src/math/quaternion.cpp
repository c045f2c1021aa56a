#include "math/quaternion.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

namespace glskin::math {
namespace {

glm::vec3 vec(const glm::quat& q) {
  return glm::vec3(q.x, q.y, q.z);
}
glm::quat make(float s, const glm::vec3& v) {
  return glm::quat(s, v.x, v.y, v.z);
}

// Below this sin Ω slerp's division is ill-conditioned and nlerp is as good (the arc is nearly straight).
constexpr float kParallelSin = 1e-4f;

}  // namespace

glm::quat quat_multiply(const glm::quat& a, const glm::quat& b) {
  const float s1 = a.w, s2 = b.w;
  const glm::vec3 v1 = vec(a), v2 = vec(b);
  return make(s1 * s2 - glm::dot(v1, v2), s1 * v2 + s2 * v1 + glm::cross(v1, v2));
}

glm::quat quat_conjugate(const glm::quat& q) {
  return make(q.w, -vec(q));
}

float quat_dot(const glm::quat& a, const glm::quat& b) {
  return a.w * b.w + glm::dot(vec(a), vec(b));
}

float quat_norm(const glm::quat& q) {
  return std::sqrt(quat_dot(q, q));
}

glm::quat quat_normalize(const glm::quat& q) {
  const float n = quat_norm(q);
  return n > 0.0f ? make(q.w / n, vec(q) / n) : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
}

glm::quat quat_inverse(const glm::quat& q) {
  const float n2 = quat_dot(q, q);
  const glm::quat c = quat_conjugate(q);
  return make(c.w / n2, vec(c) / n2);
}

glm::quat quat_exp(const glm::quat& q) {
  const glm::vec3 v = vec(q);
  const float angle = glm::length(v);
  const float e = std::exp(q.w);
  // sin‖v‖ / ‖v‖ → 1 as ‖v‖ → 0.
  const float sinc = angle > 1e-8f ? std::sin(angle) / angle : 1.0f;
  return make(e * std::cos(angle), e * sinc * v);
}

glm::quat quat_log(const glm::quat& q) {
  const glm::vec3 v = vec(q);
  const float sin_angle = glm::length(v);
  const float angle = std::atan2(sin_angle, q.w);
  const float factor = sin_angle > 1e-8f ? angle / sin_angle : 1.0f;
  return make(std::log(quat_norm(q)), factor * v);
}

glm::quat quat_pow(const glm::quat& q, float t) {
  const glm::quat l = quat_log(q);
  return quat_exp(make(t * l.w, t * vec(l)));
}

glm::quat quat_from_axis_angle(const glm::vec3& axis, float angle) {
  return make(std::cos(angle / 2.0f), std::sin(angle / 2.0f) * glm::normalize(axis));
}

AxisAngle quat_to_axis_angle(const glm::quat& q) {
  const glm::quat u = quat_normalize(q);
  const glm::vec3 v = vec(u);
  const float s = glm::length(v);
  if (s < 1e-8f) return AxisAngle{};
  return AxisAngle{v / s, 2.0f * std::atan2(s, u.w)};
}

glm::vec3 quat_rotate(const glm::quat& q, const glm::vec3& p) {
  return vec(quat_multiply(quat_multiply(q, make(0.0f, p)), quat_conjugate(q)));
}

glm::mat3 quat_to_mat3(const glm::quat& q) {
  const float w = q.w, x = q.x, y = q.y, z = q.z;
  // Columns are the images of the unit axes under q·p·q̄ (glm::mat3 is column-major: m[column][row]).
  glm::mat3 m;
  m[0] = glm::vec3(1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y));
  m[1] = glm::vec3(2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x));
  m[2] = glm::vec3(2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y));
  return m;
}

glm::quat quat_from_mat3(const glm::mat3& m) {
  // r(row, col) = m[col][row].
  auto r = [&m](int row, int col) { return m[col][row]; };
  const float trace = r(0, 0) + r(1, 1) + r(2, 2);
  glm::quat q;
  if (trace >= r(0, 0) && trace >= r(1, 1) && trace >= r(2, 2)) {
    const float s = 2.0f * std::sqrt(1.0f + trace);  // 4w
    q = glm::quat(s / 4.0f, (r(2, 1) - r(1, 2)) / s, (r(0, 2) - r(2, 0)) / s, (r(1, 0) - r(0, 1)) / s);
  } else if (r(0, 0) >= r(1, 1) && r(0, 0) >= r(2, 2)) {
    const float s = 2.0f * std::sqrt(1.0f + r(0, 0) - r(1, 1) - r(2, 2));  // 4x
    q = glm::quat((r(2, 1) - r(1, 2)) / s, s / 4.0f, (r(0, 1) + r(1, 0)) / s, (r(0, 2) + r(2, 0)) / s);
  } else if (r(1, 1) >= r(2, 2)) {
    const float s = 2.0f * std::sqrt(1.0f + r(1, 1) - r(0, 0) - r(2, 2));  // 4y
    q = glm::quat((r(0, 2) - r(2, 0)) / s, (r(0, 1) + r(1, 0)) / s, s / 4.0f, (r(1, 2) + r(2, 1)) / s);
  } else {
    const float s = 2.0f * std::sqrt(1.0f + r(2, 2) - r(0, 0) - r(1, 1));  // 4z
    q = glm::quat((r(1, 0) - r(0, 1)) / s, (r(0, 2) + r(2, 0)) / s, (r(1, 2) + r(2, 1)) / s, s / 4.0f);
  }
  if (q.w < 0.0f) q = make(-q.w, -vec(q));
  return quat_normalize(q);
}

float quat_angle_between(const glm::quat& a, const glm::quat& b) {
  const float d = std::min(1.0f, std::abs(quat_dot(quat_normalize(a), quat_normalize(b))));
  return 2.0f * std::acos(d);
}

glm::quat nlerp(const glm::quat& a, const glm::quat& b, float t) {
  const float sign = quat_dot(a, b) < 0.0f ? -1.0f : 1.0f;
  return quat_normalize(make((1 - t) * a.w + t * sign * b.w, (1 - t) * vec(a) + t * sign * vec(b)));
}

glm::quat slerp_direct(const glm::quat& a, const glm::quat& b, float t) {
  const float cos_omega = std::clamp(quat_dot(a, b), -1.0f, 1.0f);
  const float omega = std::acos(cos_omega);
  const float sin_omega = std::sin(omega);
  if (sin_omega < kParallelSin) {
    // Parallel (Ω ≈ 0): nlerp. Antiparallel (Ω ≈ π) has no unique great circle; the caller chose it.
    return quat_normalize(make((1 - t) * a.w + t * b.w, (1 - t) * vec(a) + t * vec(b)));
  }
  const float wa = std::sin((1.0f - t) * omega) / sin_omega;
  const float wb = std::sin(t * omega) / sin_omega;
  return make(wa * a.w + wb * b.w, wa * vec(a) + wb * vec(b));
}

glm::quat slerp(const glm::quat& a, const glm::quat& b, float t) {
  return quat_dot(a, b) < 0.0f ? slerp_direct(a, make(-b.w, -vec(b)), t) : slerp_direct(a, b, t);
}

glm::quat squad_control_point(const glm::quat& previous, const glm::quat& current, const glm::quat& next) {
  const glm::quat inv = quat_inverse(current);
  const glm::quat l1 = quat_log(quat_multiply(inv, next));
  const glm::quat l0 = quat_log(quat_multiply(inv, previous));
  const glm::vec3 v = -(vec(l1) + vec(l0)) / 4.0f;
  return quat_multiply(current, quat_exp(make(0.0f, v)));
}

glm::quat squad(const glm::quat& q0, const glm::quat& q1, const glm::quat& s0, const glm::quat& s1, float t) {
  // Direct slerps: the keys are already sign-aligned, and a sign flip inside would break continuity.
  return slerp_direct(slerp_direct(q0, q1, t), slerp_direct(s0, s1, t), 2.0f * t * (1.0f - t));
}

SquadSpline::SquadSpline(std::vector<glm::quat> keys) : keys_(std::move(keys)) {
  for (std::size_t i = 1; i < keys_.size(); ++i)
    if (quat_dot(keys_[i - 1], keys_[i]) < 0.0f) keys_[i] = make(-keys_[i].w, -vec(keys_[i]));
  controls_.resize(keys_.size());
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    controls_[i] = (i == 0 || i + 1 == keys_.size())
                       ? keys_[i]
                       : squad_control_point(keys_[i - 1], keys_[i], keys_[i + 1]);
  }
}

glm::quat SquadSpline::evaluate(float u) const {
  if (keys_.empty()) return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  if (keys_.size() == 1) return keys_[0];
  const int n = static_cast<int>(keys_.size()) - 1;
  const float clamped = std::clamp(u, 0.0f, static_cast<float>(n));
  const int i = std::min(static_cast<int>(std::floor(clamped)), n - 1);
  return squad(keys_[i], keys_[i + 1], controls_[i], controls_[i + 1], clamped - static_cast<float>(i));
}

glm::quat spherical_bezier(std::span<const glm::quat> controls, float t) {
  // Stack storage for the usual small degrees, so evaluation allocates nothing.
  std::array<glm::quat, 16> small;
  std::vector<glm::quat> large;
  glm::quat* b = small.data();
  if (controls.size() > small.size()) {
    large.assign(controls.begin(), controls.end());
    b = large.data();
  } else {
    std::copy(controls.begin(), controls.end(), small.begin());
  }
  const std::size_t n = controls.size();
  for (std::size_t level = 1; level < n; ++level)
    for (std::size_t i = 0; i + level < n; ++i) b[i] = slerp(b[i], b[i + 1], t);
  return b[0];
}

}  // namespace glskin::math
