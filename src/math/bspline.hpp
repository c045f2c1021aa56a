#pragma once
// Uniform cubic B-splines from de Boor points d_0..d_m: m-2 segments, parameter u in [0, m-2];
// segment i is shaped by d_i..d_{i+3}. The curve is C2 everywhere.
#include <span>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "math/bezier_spline.hpp"
#include "math/curve.hpp"

namespace glskin::math {

// Uniform cubic B-spline basis at local t: ((1-t)³, 3t³-6t²+4, -3t³+3t²+3t+1, t³) / 6.
glm::vec4 uniform_bspline_basis(float t);

glm::vec3 bspline_position(std::span<const glm::vec3> de_boor, float u);
glm::vec3 bspline_derivative(std::span<const glm::vec3> de_boor, float u);
Curve bspline_curve(std::span<const glm::vec3> de_boor);

// The same curve as a composite cubic Bézier spline, by the "A-frame" construction: each leg
// d_i d_{i+1} of the control polygon is cut in thirds; the inner Bézier points are the thirds points,
// the join points are the midpoints between the thirds points next to each de Boor point.
CubicBezierSpline bspline_to_bezier(std::span<const glm::vec3> de_boor);

}  // namespace glskin::math
