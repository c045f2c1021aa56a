#include "math/bspline.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/vec4.hpp>

namespace glskin::math {
namespace {

int locate(std::span<const glm::vec3> de_boor, float u, float& local) {
  const int n = static_cast<int>(de_boor.size()) - 3;
  const float clamped = std::clamp(u, 0.0f, static_cast<float>(n));
  const int i = std::min(static_cast<int>(std::floor(clamped)), n - 1);
  local = clamped - static_cast<float>(i);
  return i;
}

}  // namespace

glm::vec4 uniform_bspline_basis(float t) {
  const float t2 = t * t, t3 = t2 * t, s = 1.0f - t;
  return glm::vec4(s * s * s, 3.0f * t3 - 6.0f * t2 + 4.0f, -3.0f * t3 + 3.0f * t2 + 3.0f * t + 1.0f, t3) /
         6.0f;
}

glm::vec3 bspline_position(std::span<const glm::vec3> de_boor, float u) {
  float t = 0.0f;
  const int i = locate(de_boor, u, t);
  const glm::vec4 b = uniform_bspline_basis(t);
  return b.x * de_boor[i] + b.y * de_boor[i + 1] + b.z * de_boor[i + 2] + b.w * de_boor[i + 3];
}

glm::vec3 bspline_derivative(std::span<const glm::vec3> de_boor, float u) {
  float t = 0.0f;
  const int i = locate(de_boor, u, t);
  // d/dt of the basis above.
  const float s = 1.0f - t;
  const glm::vec4 db(-3.0f * s * s, 9.0f * t * t - 12.0f * t, -9.0f * t * t + 6.0f * t + 3.0f, 3.0f * t * t);
  return (db.x * de_boor[i] + db.y * de_boor[i + 1] + db.z * de_boor[i + 2] + db.w * de_boor[i + 3]) / 6.0f;
}

Curve bspline_curve(std::span<const glm::vec3> de_boor) {
  std::vector<glm::vec3> d(de_boor.begin(), de_boor.end());
  // The Bézier form gives r'' cheaply and exactly.
  const CubicBezierSpline bezier = bspline_to_bezier(d);
  return Curve{[d](float u) { return bspline_position(d, u); },
               [d](float u) { return bspline_derivative(d, u); },
               [bezier](float u) { return spline_second_derivative(bezier, u); }, 0.0f,
               static_cast<float>(d.size()) - 3.0f};
}

CubicBezierSpline bspline_to_bezier(std::span<const glm::vec3> de_boor) {
  CubicBezierSpline spline;
  const std::size_t m = de_boor.size();
  if (m < 4) return spline;
  // Thirds points of leg i (from d_i to d_{i+1}).
  auto near_third = [&](std::size_t i) { return (2.0f * de_boor[i] + de_boor[i + 1]) / 3.0f; };
  auto far_third = [&](std::size_t i) { return (de_boor[i] + 2.0f * de_boor[i + 1]) / 3.0f; };
  for (std::size_t i = 1; i + 2 < m; ++i) {
    // Join at d_i: midpoint of the far third of leg i-1 and the near third of leg i.
    spline.points.push_back(0.5f * (far_third(i - 1) + near_third(i)));
    spline.points.push_back(near_third(i));
    spline.points.push_back(far_third(i));
  }
  spline.points.push_back(0.5f * (far_third(m - 3) + near_third(m - 2)));
  return spline;
}

}  // namespace glskin::math
