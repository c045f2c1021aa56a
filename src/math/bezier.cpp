#include "math/bezier.hpp"

#include <cmath>

namespace glskin::math {

double binomial(int n, int k) {
  if (k < 0 || k > n) return 0.0;
  double c = 1.0;
  for (int j = 1; j <= k; ++j) c = c * (n - k + j) / j;
  return c;
}

float bernstein(int n, int i, float t) {
  return static_cast<float>(binomial(n, i) * std::pow(t, i) * std::pow(1.0 - t, n - i));
}

glm::vec3 bezier_bernstein(std::span<const glm::vec3> points, float t) {
  const int n = static_cast<int>(points.size()) - 1;
  glm::vec3 r(0.0f);
  for (int i = 0; i <= n; ++i) r += bernstein(n, i, t) * points[i];
  return r;
}

glm::vec3 bezier_de_casteljau(std::span<const glm::vec3> points, float t) {
  std::vector<glm::vec3> b(points.begin(), points.end());
  // Level k replaces b_i by (1-t) b_i + t b_{i+1}; after n levels b_0 is the point.
  for (std::size_t level = 1; level < b.size(); ++level)
    for (std::size_t i = 0; i + level < b.size(); ++i) b[i] = (1.0f - t) * b[i] + t * b[i + 1];
  return b.front();
}

std::vector<glm::vec3> bezier_derivative_points(std::span<const glm::vec3> points) {
  std::vector<glm::vec3> d;
  const float n = static_cast<float>(points.size()) - 1.0f;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) d.push_back(n * (points[i + 1] - points[i]));
  return d;
}

glm::vec3 bezier_derivative(std::span<const glm::vec3> points, float t) {
  if (points.size() < 2) return glm::vec3(0.0f);
  return bezier_de_casteljau(bezier_derivative_points(points), t);
}

}  // namespace glskin::math
