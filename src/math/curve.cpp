#include "math/curve.hpp"

#include <algorithm>

namespace glskin::math {

glm::vec3 second_derivative_at(const Curve& curve, float u) {
  if (curve.second_derivative) return curve.second_derivative(u);
  const float h = 1e-3f * (curve.u_end - curve.u_begin);
  const float a = std::max(curve.u_begin, u - h);
  const float b = std::min(curve.u_end, u + h);
  return (curve.derivative(b) - curve.derivative(a)) / (b - a);
}

std::vector<glm::vec3> sample_polyline(const Curve& curve, int count) {
  count = std::max(count, 2);
  std::vector<glm::vec3> points;
  points.reserve(count);
  for (int i = 0; i < count; ++i) {
    const float f = static_cast<float>(i) / static_cast<float>(count - 1);
    points.push_back(curve.position(curve.u_begin + f * (curve.u_end - curve.u_begin)));
  }
  return points;
}

}  // namespace glskin::math
