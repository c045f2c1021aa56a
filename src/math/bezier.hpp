#pragma once
// Bézier curves of any degree n = points.size() - 1, parameter t in [0, 1].
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "math/curve.hpp"

namespace glskin::math {

// Binomial coefficient C(n, k).
double binomial(int n, int k);

// Bernstein polynomial B_{i,n}(t) = C(n,i) t^i (1-t)^(n-i).
float bernstein(int n, int i, float t);

// r(t) = sum_i B_{i,n}(t) P_i (Bernstein form).
glm::vec3 bezier_bernstein(std::span<const glm::vec3> points, float t);

// The same point by de Casteljau's repeated linear interpolation (numerically stabler).
glm::vec3 bezier_de_casteljau(std::span<const glm::vec3> points, float t);

// Control points of the derivative, a Bézier curve of degree n-1: n (P_{i+1} - P_i).
std::vector<glm::vec3> bezier_derivative_points(std::span<const glm::vec3> points);

// r'(t); zero for a single point.
glm::vec3 bezier_derivative(std::span<const glm::vec3> points, float t);

// The Bézier curve as a Curve over t in [0, 1] (for arc length, frames and sampling).
Curve bezier_curve(std::vector<glm::vec3> points);

}  // namespace glskin::math
