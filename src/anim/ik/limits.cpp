#include "anim/ik/limits.hpp"

#include <algorithm>
#include <cmath>

namespace glskin::anim::ik {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

glm::vec3 unit_or(const glm::vec3& v, const glm::vec3& fallback) {
  const float len = glm::length(v);
  return len > 1e-12f && std::isfinite(len) ? v / len : fallback;
}

// Rotation by `angle` about a unit axis: (cos(θ/2), sin(θ/2) n).
glm::quat axis_angle(const glm::vec3& unit_axis, float angle) {
  const float h = 0.5f * angle;
  return glm::quat(std::cos(h), unit_axis * std::sin(h));
}

// Wraps into (-π, π].
float wrap(float angle) {
  angle = std::remainder(angle, 2.0f * kPi);
  return angle <= -kPi ? angle + 2.0f * kPi : angle;
}

// θ clamped into [lo, hi] on the circle: outside, the bound at the smaller angular distance wins.
float clamp_angle(float theta, float lo, float hi) {
  if (theta >= lo && theta <= hi) return theta;
  const float to_lo = std::abs(wrap(theta - lo));
  const float to_hi = std::abs(wrap(theta - hi));
  return to_lo <= to_hi ? lo : hi;
}

}  // namespace

JointLimit hinge_limit(const glm::quat& reference, const glm::vec3& axis, float min_angle, float max_angle) {
  JointLimit limit;
  limit.kind = LimitKind::Hinge;
  limit.reference = reference;
  limit.axis = unit_or(axis, glm::vec3(1.0f, 0.0f, 0.0f));
  limit.min_angle = std::min(min_angle, max_angle);
  limit.max_angle = std::max(min_angle, max_angle);
  return limit;
}

JointLimit cone_twist_limit(const glm::quat& reference, const glm::vec3& twist_axis, float cone_angle,
                            float min_twist, float max_twist) {
  JointLimit limit;
  limit.kind = LimitKind::ConeTwist;
  limit.reference = reference;
  limit.axis = unit_or(twist_axis, glm::vec3(0.0f, 1.0f, 0.0f));
  limit.cone_angle = std::clamp(cone_angle, 0.0f, kPi);
  limit.min_twist = std::min(min_twist, max_twist);
  limit.max_twist = std::max(min_twist, max_twist);
  return limit;
}

SwingTwist swing_twist(const glm::quat& q, const glm::vec3& axis) {
  const glm::vec3 n = unit_or(axis, glm::vec3(0.0f, 1.0f, 0.0f));
  const glm::vec3 v(q.x, q.y, q.z);
  const glm::vec3 p = glm::dot(v, n) * n;
  SwingTwist out;
  const float len = std::sqrt(q.w * q.w + glm::dot(p, p));
  if (len > 1e-9f) out.twist = glm::quat(q.w / len, p / len);
  out.swing = q * glm::conjugate(out.twist);
  return out;
}

float twist_angle(const glm::quat& twist, const glm::vec3& axis) {
  const glm::vec3 n = unit_or(axis, glm::vec3(0.0f, 1.0f, 0.0f));
  return wrap(2.0f * std::atan2(glm::dot(glm::vec3(twist.x, twist.y, twist.z), n), twist.w));
}

glm::quat clamp_to_limit(const JointLimit& limit, const glm::quat& local_rotation) {
  const glm::quat q = glm::normalize(local_rotation);
  if (limit.kind == LimitKind::None) return q;
  const glm::quat ref = glm::normalize(limit.reference);
  const glm::quat r = glm::conjugate(ref) * q;
  const glm::vec3 n = unit_or(limit.axis, glm::vec3(0.0f, 1.0f, 0.0f));
  const SwingTwist st = swing_twist(r, n);
  const float theta = twist_angle(st.twist, n);
  if (limit.kind == LimitKind::Hinge) {
    // A hinge has one degree of freedom: the swing is dropped, the twist angle clamped.
    return glm::normalize(ref * axis_angle(n, clamp_angle(theta, limit.min_angle, limit.max_angle)));
  }
  glm::quat swing = st.swing;
  if (swing.w < 0.0f) swing = -swing;
  const glm::vec3 sv(swing.x, swing.y, swing.z);
  const float s = glm::length(sv);
  const float swing_angle = 2.0f * std::atan2(s, swing.w);
  if (swing_angle > limit.cone_angle && s > 1e-12f) swing = axis_angle(sv / s, limit.cone_angle);
  const glm::quat twist = axis_angle(n, clamp_angle(theta, limit.min_twist, limit.max_twist));
  return glm::normalize(ref * swing * twist);
}

bool satisfies_limit(const JointLimit& limit, const glm::quat& local_rotation, float epsilon) {
  if (limit.kind == LimitKind::None) return true;
  const glm::quat q = glm::normalize(local_rotation);
  const glm::quat r = glm::conjugate(glm::normalize(limit.reference)) * q;
  const glm::vec3 n = unit_or(limit.axis, glm::vec3(0.0f, 1.0f, 0.0f));
  const SwingTwist st = swing_twist(r, n);
  const float theta = twist_angle(st.twist, n);
  const float swing_angle =
      2.0f * std::atan2(glm::length(glm::vec3(st.swing.x, st.swing.y, st.swing.z)), std::abs(st.swing.w));
  if (limit.kind == LimitKind::Hinge) {
    return swing_angle <= epsilon && theta >= limit.min_angle - epsilon && theta <= limit.max_angle + epsilon;
  }
  return swing_angle <= limit.cone_angle + epsilon && theta >= limit.min_twist - epsilon &&
         theta <= limit.max_twist + epsilon;
}

}  // namespace glskin::anim::ik
