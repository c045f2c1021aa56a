#pragma once
// A parametric space curve r(u), u in [u_begin, u_end], given by functions: the common currency
// between the curve types (Bézier, B-spline, Hermite, torus knot), arc length and path frames.
#include <functional>
#include <vector>

#include <glm/vec3.hpp>

namespace glskin::math {

struct Curve {
  std::function<glm::vec3(float)> position;           // r(u)
  std::function<glm::vec3(float)> derivative;         // r'(u)
  std::function<glm::vec3(float)> second_derivative;  // r''(u); may be empty (then finite differences)
  float u_begin = 0.0f;
  float u_end = 1.0f;
};

// r''(u): the curve's own function when it has one, else a central difference of r'.
glm::vec3 second_derivative_at(const Curve& curve, float u);

// count >= 2 points r(u) at equal parameter steps from u_begin to u_end: a polyline for drawing.
std::vector<glm::vec3> sample_polyline(const Curve& curve, int count);

}  // namespace glskin::math
