#pragma once
// Frames along a curve: Frenet (from r', r'') and rotation-minimizing (Wang et al. 2008).
#include <span>
#include <vector>

#include "anim/path/frame.hpp"
#include "math/curve.hpp"

namespace glskin::anim::path {

// Frenet frame at u: T = r'/‖r'‖, B = (r' × r'')/‖r' × r''‖, N = B × T. Where the curvature vanishes
// (straight pieces, inflections) it is undefined; there N is taken perpendicular to T in the plane of
// T and fallback_up (or any perpendicular when T ∥ fallback_up), and defined is set false.
Frame frenet_frame(const math::Curve& curve, float u, const glm::vec3& fallback_up = {0.0f, 1.0f, 0.0f},
                   bool* defined = nullptr);
std::vector<Frame> frenet_frames(const math::Curve& curve, std::span<const float> parameters);

// One step of the double reflection method (Wang, Jüttler, Zheng, Liu 2008, "Computation of rotation
// minimizing frames"): reflect the frame at `from` in the bisector plane of the chord to `to_position`,
// then in the plane that maps the reflected tangent onto to_tangent. Two reflections make a rotation.
Frame double_reflection_step(const Frame& from, const glm::vec3& to_position, const glm::vec3& to_tangent);

// Rotation-minimizing frames at the given ascending parameters, propagated from the first one, whose
// normal is initial_normal made perpendicular to the tangent. Well-defined on straight segments and at
// inflections; zero twist about the tangent by construction (up to O(h⁴) per step).
std::vector<Frame> rotation_minimizing_frames(const math::Curve& curve, std::span<const float> parameters,
                                              const glm::vec3& initial_normal);

// count >= 2 parameters equally spaced over the curve's domain (for the two functions above).
std::vector<float> uniform_parameters(const math::Curve& curve, int count);

// A vector perpendicular to the unit vector t, in the plane of t and hint where possible.
glm::vec3 perpendicular_to(const glm::vec3& t, const glm::vec3& hint);

}  // namespace glskin::anim::path
