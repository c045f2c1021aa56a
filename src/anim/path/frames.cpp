#include "anim/path/frames.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace glskin::anim::path {

glm::vec3 perpendicular_to(const glm::vec3& t, const glm::vec3& hint) {
  glm::vec3 n = hint - glm::dot(hint, t) * t;
  if (glm::length(n) < 1e-4f) {
    // hint ∥ t: use the coordinate axis least aligned with t.
    const glm::vec3 a = glm::abs(t);
    const glm::vec3 axis = (a.x <= a.y && a.x <= a.z) ? glm::vec3(1, 0, 0)
                           : (a.y <= a.z)             ? glm::vec3(0, 1, 0)
                                                      : glm::vec3(0, 0, 1);
    n = axis - glm::dot(axis, t) * t;
  }
  return glm::normalize(n);
}

Frame frenet_frame(const math::Curve& curve, float u, const glm::vec3& fallback_up, bool* defined) {
  Frame f;
  const glm::vec3 d1 = curve.derivative(u);
  const glm::vec3 d2 = math::second_derivative_at(curve, u);
  f.position = curve.position(u);
  f.tangent = glm::normalize(d1);
  const glm::vec3 b = glm::cross(d1, d2);
  // ‖r' × r''‖ / ‖r'‖³ is the curvature; compare it relative to the scale of the derivatives.
  const bool ok = glm::length(b) > 1e-6f * glm::length(d1) * std::max(glm::length(d2), glm::length(d1));
  if (defined) *defined = ok;
  if (ok) {
    f.binormal = glm::normalize(b);
    f.normal = glm::cross(f.binormal, f.tangent);
  } else {
    f.normal = perpendicular_to(f.tangent, fallback_up);
    f.binormal = glm::cross(f.tangent, f.normal);
  }
  update_orientation(f);
  return f;
}

std::vector<Frame> frenet_frames(const math::Curve& curve, std::span<const float> parameters) {
  std::vector<Frame> frames;
  frames.reserve(parameters.size());
  for (float u : parameters) frames.push_back(frenet_frame(curve, u));
  return frames;
}

Frame double_reflection_step(const Frame& from, const glm::vec3& to_position, const glm::vec3& to_tangent) {
  Frame next;
  next.position = to_position;
  next.tangent = glm::normalize(to_tangent);
  // Reflection 1 in the plane bisecting the chord v1 = x_{i+1} - x_i.
  const glm::vec3 v1 = to_position - from.position;
  const float c1 = glm::dot(v1, v1);
  glm::vec3 r_l = from.normal, t_l = from.tangent;
  if (c1 > 0.0f) {
    r_l = from.normal - (2.0f / c1) * glm::dot(v1, from.normal) * v1;
    t_l = from.tangent - (2.0f / c1) * glm::dot(v1, from.tangent) * v1;
  }
  // Reflection 2 maps the reflected tangent t_l onto t_{i+1}.
  const glm::vec3 v2 = next.tangent - t_l;
  const float c2 = glm::dot(v2, v2);
  glm::vec3 r = r_l;
  if (c2 > 0.0f) r = r_l - (2.0f / c2) * glm::dot(v2, r_l) * v2;
  // Remove the rounding drift so the frame stays orthonormal over long runs.
  next.normal = perpendicular_to(next.tangent, r);
  next.binormal = glm::cross(next.tangent, next.normal);
  update_orientation(next);
  return next;
}

std::vector<Frame> rotation_minimizing_frames(const math::Curve& curve, std::span<const float> parameters,
                                              const glm::vec3& initial_normal) {
  std::vector<Frame> frames;
  if (parameters.empty()) return frames;
  frames.reserve(parameters.size());
  Frame first;
  first.position = curve.position(parameters[0]);
  first.tangent = glm::normalize(curve.derivative(parameters[0]));
  first.normal = perpendicular_to(first.tangent, initial_normal);
  first.binormal = glm::cross(first.tangent, first.normal);
  update_orientation(first);
  frames.push_back(first);
  for (std::size_t i = 1; i < parameters.size(); ++i)
    frames.push_back(double_reflection_step(frames.back(), curve.position(parameters[i]),
                                            curve.derivative(parameters[i])));
  return frames;
}

std::vector<float> uniform_parameters(const math::Curve& curve, int count) {
  count = std::max(count, 2);
  std::vector<float> u(count);
  for (int i = 0; i < count; ++i)
    u[i] =
        curve.u_begin + (curve.u_end - curve.u_begin) * static_cast<float>(i) / static_cast<float>(count - 1);
  return u;
}

}  // namespace glskin::anim::path
